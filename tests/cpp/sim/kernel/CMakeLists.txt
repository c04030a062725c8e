blursim_test(test_kernel
  SOURCES
    test_clock_domain.cpp
    test_event_queue.cpp
    test_fifo.cpp
    test_pipeline.cpp
    test_stats_registry.cpp
    test_unit.cpp
    test_thread_pool.cpp
  DEPS blursim_core)
