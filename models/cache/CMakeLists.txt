# The memoization cache of shaded quads (MODEL.md §6) and its replacement policies, which register
# themselves by name (PLUGINS: linked whole).
blursim_library(blursim_cache PLUGINS SOURCES
  fifo_policy.cpp
  key_index.cpp
  lru_policy.cpp
  lru_stack.cpp
  memo_cache.cpp
  plru_policy.cpp
  random_policy.cpp
  sort_last_caches.cpp
  sort_last_stacks.cpp
  way_list.cpp
  DEPS)
