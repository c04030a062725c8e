blursim_test(test_cache
  SOURCES
    test_memo_cache_config.cpp
    test_memo_cache_lookup.cpp
    test_memo_cache_tags.cpp
    test_lru_stack.cpp
    test_quad_key.cpp
    test_reference_equivalence.cpp
    test_replacement_registry.cpp
    test_sort_last_caches.cpp
  DEPS blursim_cache)
