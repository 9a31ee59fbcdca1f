#pragma once
/// The build's git revision, as records and model manifests name it.
#include <string>

namespace foresight {

/// The checkout's short revision at build time, with "-dirty" when tracked files differed from
/// it, or "unknown" outside a git checkout (cmake/GitRevision.cmake, refreshed at every build).
std::string gitRevision();

}  // namespace foresight
