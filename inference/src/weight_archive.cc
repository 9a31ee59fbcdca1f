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
    if (method != 0 || size != raw_size) {
      fail("entry '" + name + "' is compressed (method " + std::to_string(method) +
           "); PyTorch stores entries uncompressed");
    }
    if (local + 30 > bytes.size() || le(bytes, size_t(local), 4) != 0x04034b50u) {
      fail("entry '" + name + "': its local header is missing or damaged");
    }
    const uint64_t data = local + 30 + le(bytes, size_t(local) + 26, 2) + le(bytes, size_t(local) + 28, 2);
    if (data + size > bytes.size()) fail("entry '" + name + "' runs past the end of the file (truncated?)");
    const uint32_t actual = uint32_t(::crc32(0L, reinterpret_cast<const Bytef*>(bytes.data() + data),
                                             uInt(size)));
    if (actual != crc) fail("entry '" + name + "' fails its CRC-32 check (the bytes changed)");
    at += 46 + name_len + extra_len + comment_len;
  }
}

}  // namespace foresight
