#pragma once
// Where the files that ship with the tool live (resources/: per-source pipeline configs, the
// trained ball models). The environment variable SV_RESOURCES_DIR, when set and not empty, wins
// (an installed copy, a test); else the source tree's resources/ folder this build was configured
// from (the SV_RESOURCES_DIR compile definition).
#include <filesystem>

namespace sv::vision {

std::filesystem::path ResourcesDir();

}  // namespace sv::vision
