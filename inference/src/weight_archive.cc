#include "weight_archive.h"

#include <zlib.h>

#include <cstdint>
#include <stdexcept>

namespace foresight {
namespace {

uint32_t le(std::string_view b, size_t at, int n) {
  uint32_t v = 0;
  for (int k = 0; k < n; ++k) v |= uint32_t(uint8_t(b[at + size_t(k)])) << (8 * k);
  return v;
}

// The CRC-32 of a deflated entry's data, inflated through a fixed buffer (never more than the
// `raw_size` the directory declares).
template <typename Fail>
uint32_t inflatedCrc(std::string_view deflated, uint64_t raw_size, const Fail& fail) {
  z_stream z{};
  if (inflateInit2(&z, -MAX_WBITS) != Z_OK) fail("cannot start zlib");
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(deflated.data()));
  z.avail_in = uInt(deflated.size());
  unsigned char buffer[1 << 15];
  uLong crc = ::crc32(0L, Z_NULL, 0);
  uint64_t out = 0;
  int rc = Z_OK;
  while (rc != Z_STREAM_END) {
    z.next_out = buffer;
    z.avail_out = sizeof(buffer);
    rc = inflate(&z, Z_NO_FLUSH);
    const size_t n = sizeof(buffer) - z.avail_out;
    out += n;
    if ((rc != Z_OK && rc != Z_STREAM_END) || (rc == Z_OK && n == 0 && z.avail_in == 0) ||
        out > raw_size) {
      inflateEnd(&z);
      fail("its deflated data are damaged");
    }
    crc = ::crc32(crc, buffer, uInt(n));
  }
  inflateEnd(&z);
  if (out != raw_size) fail("inflates to " + std::to_string(out) + " bytes, the directory says " + std::to_string(raw_size));
  return uint32_t(crc);
}

}  // namespace

void verifyZipArchive(std::string_view bytes, const std::string& where) {
  if (bytes.size() < 4 || bytes.substr(0, 4) != std::string_view("PK\x03\x04", 4)) return;
  auto fail = [&](const std::string& what) {
    throw std::invalid_argument(where + ": damaged weight file (zip archive): " + what);
  };
  // The end-of-central-directory record: 22 bytes plus a comment of up to 65535, at the end.
  constexpr size_t kEocd = 22;
  if (bytes.size() < kEocd) fail("no end-of-central-directory record (truncated?)");
  size_t eocd = std::string_view::npos;
  const size_t lowest = bytes.size() > kEocd + 65535 ? bytes.size() - kEocd - 65535 : 0;
  for (size_t at = bytes.size() - kEocd + 1; at-- > lowest;) {
    if (le(bytes, at, 4) == 0x06054b50u && at + kEocd + le(bytes, at + 20, 2) == bytes.size()) {
      eocd = at;
      break;
    }
  }
  if (eocd == std::string_view::npos) fail("no end-of-central-directory record (truncated?)");
  const uint32_t entries = le(bytes, eocd + 10, 2);
  const uint64_t dir_size = le(bytes, eocd + 12, 4), dir_offset = le(bytes, eocd + 16, 4);
  if (dir_offset == 0xFFFFFFFFu || entries == 0xFFFFu) {
    // ZIP64: PyTorch writes it past 4 GiB or 65535 entries; no scene-completion network is that
    // large. Its records would need their own bounds checks, so it is refused, not skipped.
    fail("a ZIP64 archive (over 4 GiB or 65535 entries), which this reader does not take");
  }
  if (dir_offset + dir_size > eocd) fail("the central directory lies outside the file");
  size_t at = size_t(dir_offset);
  for (uint32_t i = 0; i < entries; ++i) {
    if (at + 46 > eocd || le(bytes, at, 4) != 0x02014b50u) {
      fail("central directory entry " + std::to_string(i) + " is damaged");
    }
    const uint32_t method = le(bytes, at + 10, 2), crc = le(bytes, at + 16, 4);
    const uint64_t size = le(bytes, at + 20, 4), raw_size = le(bytes, at + 24, 4);
    const size_t name_len = le(bytes, at + 28, 2), extra_len = le(bytes, at + 30, 2),
                 comment_len = le(bytes, at + 32, 2);
    const uint64_t local = le(bytes, at + 42, 4);
    if (at + 46 + name_len > eocd) fail("central directory entry " + std::to_string(i) + " is damaged");
    const std::string name(bytes.substr(at + 46, name_len));
    if (method != 0 && method != 8) {
      fail("entry '" + name + "' uses compression method " + std::to_string(method) +
           ", allowed: 0 (stored, what PyTorch writes) or 8 (deflate)");
    }
    if (method == 0 && size != raw_size) {
      fail("entry '" + name + "' is stored but its sizes differ");
    }
    if (local + 30 > bytes.size() || le(bytes, size_t(local), 4) != 0x04034b50u) {
      fail("entry '" + name + "': its local header is missing or damaged");
    }
    const uint64_t data = local + 30 + le(bytes, size_t(local) + 26, 2) + le(bytes, size_t(local) + 28, 2);
    if (data + size > bytes.size()) fail("entry '" + name + "' runs past the end of the file (truncated?)");
    const uint32_t actual = method == 0 ? uint32_t(::crc32(0L, reinterpret_cast<const Bytef*>(bytes.data() + data), uInt(size)))
                                        : inflatedCrc(bytes.substr(size_t(data), size_t(size)), raw_size,
                                                      [&](const std::string& what) { fail("entry '" + name + "': " + what); });
    if (actual != crc) fail("entry '" + name + "' fails its CRC-32 check (the bytes changed)");
    at += 46 + name_len + extra_len + comment_len;
  }
}

}  // namespace foresight
