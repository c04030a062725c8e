# sim/kernel: statistics registry, errors, build information (later: the event queue). Includes
# nothing of ours.
blursim_library(blursim_kernel
  SOURCES stats.cpp ${BLURSIM_GIT_REVISION_CPP}
  DEPS)
add_dependencies(blursim_kernel blursim_git_revision)
