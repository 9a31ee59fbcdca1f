#pragma once
// Weight files are zip archives (PyTorch's format: entries stored; other writers deflate them,
// as the thesis golden files are). libtorch's
// reader does not check the entries' CRC-32s, so a damaged file loads and predicts garbage;
// this check runs first, on the bytes, without libtorch.
#include <string>
#include <string_view>

namespace foresight {

/// Returns normally if `bytes` do not start like a zip archive (the caller's reader judges
/// them) or if every entry of the central directory lies inside the file and its stored data
/// match their CRC-32. Otherwise throws std::invalid_argument naming `where` and the entry.
void verifyZipArchive(std::string_view bytes, const std::string& where);

}  // namespace foresight
