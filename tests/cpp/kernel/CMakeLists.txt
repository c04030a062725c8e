blursim_test(test_kernel
  SOURCES test_clock_domain.cpp test_event_queue.cpp test_fifo.cpp test_unit.cpp test_pipeline.cpp
  DEPS blursim_core)
