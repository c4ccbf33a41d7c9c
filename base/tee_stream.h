#pragma once

#include <ostream>
#include <sstream>
#include <streambuf>
#include <string>

namespace penetrator::base
{
  /**
   * An output stream that writes to the terminal as it goes and keeps a copy
   * of everything for run.log, so progress is seen live and the log is
   * complete.
   */
  class TeeStream : public std::ostream
  {
  public:
    /// @p earlier: what an interrupted run printed before, the start of the copy (not printed again).
    explicit TeeStream(std::ostream &terminal, const std::string &earlier = std::string())
        : std::ostream(&buffer_)
        , copy_(earlier, std::ios_base::out | std::ios_base::ate)
        , buffer_(terminal.rdbuf(), copy_.rdbuf())
    {
    }

    std::string copy() const { return copy_.str(); }

  private:
    class TeeBuffer : public std::streambuf
    {
    public:
      TeeBuffer(std::streambuf *first, std::streambuf *second)
          : first_(first)
          , second_(second)
      {
      }

    protected:
      int_type overflow(int_type c) override
      {
        if (traits_type::eq_int_type(c, traits_type::eof()))
          return traits_type::not_eof(c);
        const bool ok = first_->sputc(traits_type::to_char_type(c)) != traits_type::eof() &&
                        second_->sputc(traits_type::to_char_type(c)) != traits_type::eof();
        return ok ? c : traits_type::eof();
      }

      int sync() override { return first_->pubsync() == 0 && second_->pubsync() == 0 ? 0 : -1; }

    private:
      std::streambuf *first_;
      std::streambuf *second_;
    };

    std::ostringstream copy_;
    TeeBuffer buffer_;
  };
} // namespace penetrator::base
