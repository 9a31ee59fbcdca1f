#include "foresight/io/git_revision.h"

#include "foresight_git_revision.h"  // generated at build time (cmake/GitRevision.cmake)

namespace foresight {

std::string gitRevision() { return FORESIGHT_GIT_REVISION; }

}  // namespace foresight
