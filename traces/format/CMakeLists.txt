# blursim_traces: the trace data model, reader, writer and validation. Includes nothing of ours.
blursim_library(blursim_traces
  SOURCES chunk_codec.cpp format_spec.cpp location.cpp payload_reader.cpp reader.cpp
          trace_summary.cpp validate.cpp writer.cpp
  DEPS glm::glm zstd::libzstd_shared ZLIB::ZLIB)
