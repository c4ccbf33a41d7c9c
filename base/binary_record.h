#pragma once

#include <cstdint>
#include <cstring>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace penetrator::base
{
  /**
   * 64-bit FNV-1a hash of a byte sequence: the checksum of a record and the
   * fingerprint of a setup (mesh, parameters) a checkpoint must match. Add
   * only types without padding bytes (numbers, arrays of numbers), so that
   * equal values give equal hashes.
   */
  class Fingerprint
  {
  public:
    void add_bytes(const void *data, std::size_t size);

    template <typename T>
    void add(const T &value)
    {
      static_assert(std::is_arithmetic_v<T>, "hash numbers one by one: structs may have padding bytes");
      add_bytes(&value, sizeof(T));
    }

    template <typename T>
    void add(const std::vector<T> &values)
    {
      static_assert(std::is_arithmetic_v<T>, "hash numbers one by one: structs may have padding bytes");
      add<std::uint64_t>(values.size());
      add_bytes(values.data(), values.size() * sizeof(T));
    }

    std::uint64_t value() const { return hash; }

  private:
    std::uint64_t hash = 14695981039346656037ULL;
  };

  /// Native-endian binary encoding of numbers, arrays and strings into a byte string.
  class BinaryWriter
  {
  public:
    template <typename T>
    void value(const T &v)
    {
      static_assert(std::is_arithmetic_v<T>, "write structs field by field");
      bytes_.append(reinterpret_cast<const char *>(&v), sizeof(T));
    }

    /// The count, then the values.
    template <typename T>
    void array(const T *values, const std::size_t count)
    {
      static_assert(std::is_arithmetic_v<T>, "write structs field by field");
      value<std::uint64_t>(count);
      bytes_.append(reinterpret_cast<const char *>(values), count * sizeof(T));
    }

    void string(const std::string &text) { array(text.data(), text.size()); }

    const std::string &bytes() const { return bytes_; }

  private:
    std::string bytes_;
  };

  /**
   * Reads what BinaryWriter wrote, in the same order. Throws
   * std::invalid_argument naming `what` when the bytes run out or a count
   * differs from the expected one.
   */
  class BinaryReader
  {
  public:
    BinaryReader(const std::string &bytes, const std::string &what)
        : bytes(bytes)
        , what(what)
    {
    }

    template <typename T>
    T value()
    {
      static_assert(std::is_arithmetic_v<T>, "read structs field by field");
      T v;
      std::memcpy(&v, take(sizeof(T)), sizeof(T));
      return v;
    }

    /// Reads an array written with `count` values into `values`.
    template <typename T>
    void array(T *values, const std::size_t count)
    {
      static_assert(std::is_arithmetic_v<T>, "read structs field by field");
      const auto stored = value<std::uint64_t>();
      if (stored != count)
        throw std::invalid_argument(what + " holds an array of " + std::to_string(stored) + " values where " +
                                    std::to_string(count) + " are expected");
      if (count > 0)
        std::memcpy(values, take(count * sizeof(T)), count * sizeof(T));
    }

    std::string string()
    {
      const auto size = value<std::uint64_t>();
      return std::string(take(size), size);
    }

    bool at_end() const { return position == bytes.size(); }

  private:
    const char *take(std::size_t size);

    const std::string &bytes;
    const std::string what;
    std::size_t position = 0;
  };

  /**
   * A self-checking record on a stream: the tag `kind` (which file this is),
   * the format version, the payload's size, the payload and its checksum.
   * The reader refuses, with a message naming `kind`, a stream of another
   * kind or version and a truncated or corrupted one.
   */
  void write_record(std::ostream &out, const std::string &kind, std::uint32_t version,
                    const std::string &payload);
  /// The payload of a record written by write_record(); throws std::invalid_argument as documented there.
  std::string read_record(std::istream &in, const std::string &kind, std::uint32_t version);
} // namespace penetrator::base
