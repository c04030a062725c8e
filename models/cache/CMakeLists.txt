# The memoization cache of shaded quads (MODEL.md §6) and its replacement policies.
blursim_library(blursim_cache SOURCES
  fifo_policy.cpp
  key_index.cpp
  lru_policy.cpp
  memo_cache.cpp
  random_policy.cpp
  replacement_policy.cpp
  sort_last_caches.cpp
  tree_plru_policy.cpp
  way_list.cpp)
