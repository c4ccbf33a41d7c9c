#include "base/binary_record.h"

#include <algorithm>
#include <istream>
#include <ostream>

namespace penetrator::base
{
  void Fingerprint::add_bytes(const void *data, const std::size_t size)
  {
    const auto *byte = static_cast<const unsigned char *>(data);
    for (std::size_t i = 0; i < size; ++i)
      {
        hash ^= byte[i];
        hash *= 1099511628211ULL;
      }
  }

  const char *BinaryReader::take(const std::size_t size)
  {
    if (size > bytes.size() - position)
      throw std::invalid_argument(what + " ends before all its data");
    const char *start = bytes.data() + position;
    position += size;
    return start;
  }

  namespace
  {
    std::uint64_t checksum(const std::string &payload)
    {
      Fingerprint fingerprint;
      fingerprint.add_bytes(payload.data(), payload.size());
      return fingerprint.value();
    }
  } // namespace

  void write_record(std::ostream &out, const std::string &kind, const std::uint32_t version,
                    const std::string &payload)
  {
    BinaryWriter head;
    head.string(kind);
    head.value(version);
    head.value<std::uint64_t>(payload.size());
    out.write(head.bytes().data(), head.bytes().size());
    out.write(payload.data(), payload.size());
    const std::uint64_t sum = checksum(payload);
    out.write(reinterpret_cast<const char *>(&sum), sizeof(sum));
    if (!out)
      throw std::runtime_error("writing the " + kind + " failed");
  }

  std::string read_record(std::istream &in, const std::string &kind, const std::uint32_t version)
  {
    const auto read = [&](const std::size_t size) {
      std::string bytes(size, '\0');
      in.read(bytes.data(), size);
      if (static_cast<std::size_t>(in.gcount()) != size)
        throw std::invalid_argument("the " + kind + " is truncated (the file ends before its data)");
      return bytes;
    };
    // The tag is read with the expected length, so that a foreign file cannot
    // make the reader allocate an arbitrary amount.
    BinaryWriter expected_tag;
    expected_tag.string(kind);
    std::string tag(expected_tag.bytes().size(), '\0');
    in.read(tag.data(), tag.size());
    if (static_cast<std::size_t>(in.gcount()) != tag.size() || tag != expected_tag.bytes())
      throw std::invalid_argument("the file is not a " + kind);

    const std::string head_bytes = read(sizeof(std::uint32_t) + sizeof(std::uint64_t));
    BinaryReader head(head_bytes, "the " + kind);
    const auto stored_version = head.value<std::uint32_t>();
    if (stored_version != version)
      throw std::invalid_argument("the " + kind + " has format version " + std::to_string(stored_version) +
                                  "; this program reads version " + std::to_string(version));
    // In pieces, so that a corrupted size meets the end of the stream before
    // it can exhaust the memory.
    const auto size = head.value<std::uint64_t>();
    std::string payload;
    while (payload.size() < size)
      payload += read(std::min<std::uint64_t>(size - payload.size(), std::uint64_t(1) << 26));
    const std::string sum_bytes = read(sizeof(std::uint64_t));
    std::uint64_t stored_sum;
    std::memcpy(&stored_sum, sum_bytes.data(), sizeof(stored_sum));
    if (stored_sum != checksum(payload))
      throw std::invalid_argument("the " + kind + " is corrupted (checksum mismatch)");
    return payload;
  }
} // namespace penetrator::base
