# Captures the git revision at build time (not only at configure time) into a generated source,
# rewritten only when the revision changes so that an unchanged tree does not relink.
set(BLURSIM_GIT_REVISION_CPP ${CMAKE_BINARY_DIR}/generated/git_revision.cpp)
add_custom_target(blursim_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${BLURSIM_GIT_REVISION_CPP}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/WriteGitRevision.cmake
  BYPRODUCTS ${BLURSIM_GIT_REVISION_CPP}
  COMMENT "Capturing git revision")
