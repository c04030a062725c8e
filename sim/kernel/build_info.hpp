// Version and git revision of this build, captured at build time (cmake/WriteGitRevision.cmake).
#pragma once

namespace blursim::kernel {
const char* build_version();
const char* build_git_revision();
}  // namespace blursim::kernel
