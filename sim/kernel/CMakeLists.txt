# sim/kernel: statistics registry, errors, build information, and the discrete-event kernel
# (clock domains, event queue, engine, units, FIFOs, ready-made stages), the host thread count
# (threads.hpp: a pool of sleeping workers). Includes nothing of ours.
blursim_library(blursim_kernel
  SOURCES stats.cpp clock_domain.cpp engine.cpp unit.cpp fifo.cpp stages.cpp threads.cpp
          ${BLURSIM_GIT_REVISION_CPP}
  DEPS Threads::Threads)
add_dependencies(blursim_kernel blursim_git_revision)
