# blursim_traces: the trace data model, reader, writer and validation. Includes nothing of ours.
add_library(blursim_traces INTERFACE)
target_include_directories(blursim_traces INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(blursim_traces INTERFACE glm::glm)
