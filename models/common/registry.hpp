// A table of named implementations of one interface that fills itself: each implementation's
// file registers its factory under its name with BLURSIM_REGISTER, so adding a replacement
// policy, a shading grid or a pixel filter is one new file and no central list to edit
// (the way Ramulator 2 and Mitsuba add components). Libraries holding registrations are linked
// whole (blursim_library(... PLUGINS), cmake/BlursimTargets.cmake) so the linker keeps files that
// nothing else references.
//
//   using PolicyRegistry = Registry<PolicyFactory>;              // in the interface's header
//   BLURSIM_REGISTER(PolicyRegistry, "lru", 0, &make_lru_policy);  // in lru_policy.cpp
//
// `order` fixes the listing order (config docs, `blursim info`), independent of link order.
// A table is identified by its type: two registries whose factories have the same type share one
// table unless one of them passes its own Tag (any type, e.g. an empty struct).
#pragma once

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace blursim {

template <class Factory, class Tag = Factory>
class Registry {
 public:
  struct Entry {
    std::string name;
    int order;
    Factory factory;
  };

  // A second registration under the same name is a bug; it happens during static
  // initialisation, before anything could catch an exception, so it aborts with a message.
  static bool add(std::string name, int order, Factory factory) {
    if (find(name) != nullptr) {
      std::fprintf(stderr, "blursim: internal error: \"%s\" is registered twice\n", name.c_str());
      std::abort();
    }
    auto& list = entries();
    list.push_back({std::move(name), order, std::move(factory)});
    std::stable_sort(list.begin(), list.end(),
                     [](const Entry& a, const Entry& b) { return a.order < b.order; });
    return true;
  }
  // nullptr when no implementation has that name.
  static const Entry* find(std::string_view name) {
    for (const Entry& e : entries())
      if (e.name == name) return &e;
    return nullptr;
  }
  static const std::vector<Entry>& all() { return entries(); }
  static std::vector<std::string> names() {
    std::vector<std::string> out;
    for (const Entry& e : entries()) out.push_back(e.name);
    return out;
  }

 private:
  // A function-local static: registrations run during static initialisation, in any file order.
  static std::vector<Entry>& entries() {
    static std::vector<Entry> list;
    return list;
  }
};

}  // namespace blursim

#define BLURSIM_REGISTRY_CONCAT_INNER(a, b) a##b
#define BLURSIM_REGISTRY_CONCAT(a, b) BLURSIM_REGISTRY_CONCAT_INNER(a, b)
#define BLURSIM_REGISTER(RegistryType, name, order, factory)                                  \
  [[maybe_unused]] static const bool BLURSIM_REGISTRY_CONCAT(blursim_registered_, __LINE__) = \
      RegistryType::add(name, order, factory)
