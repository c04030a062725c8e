// The timed mapper's quads in flight, by key: an open-addressing table with linear probing, at
// most half full, grown by doubling, and backward-shift deletion (no tombstones). Every hit
// looks a key up here and almost always finds nothing, so a probe must be one cache line, not a
// node-based map's pointer chase. Only found, inserted and erased by key, never iterated, so
// its layout cannot reach any output.
#pragma once

#include <cstdint>
#include <vector>

#include "models/cache/quad_key.hpp"

namespace blursim::pipeline::timed {

// A quad between its miss and its completion.
struct Pending {
  std::uint32_t shadings = 0;  // more than one if the quad missed again while being shaded
  std::uint32_t waiting = 0;   // samples of hits waiting for it
};

class PendingQuads {
 public:
  PendingQuads() : slots_(16) {}

  // The key's record, or null.
  Pending* find(const cache::QuadKey& key) {
    if (size_ == 0) return nullptr;  // no quad in flight: not even a hash
    for (std::size_t i = home(key);; i = (i + 1) & mask()) {
      Slot& s = slots_[i];
      if (!s.used) return nullptr;
      if (s.key == key) return &s.value;
    }
  }
  // The key's record, a new zero one if it had none.
  Pending& operator[](const cache::QuadKey& key) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    std::size_t i = home(key);
    for (; slots_[i].used; i = (i + 1) & mask())
      if (slots_[i].key == key) return slots_[i].value;
    slots_[i] = {key, {}, true};
    ++size_;
    return slots_[i].value;
  }
  // Removes the key's record, if it has one.
  void erase(const cache::QuadKey& key) {
    std::size_t i = home(key);
    for (; slots_[i].used; i = (i + 1) & mask())
      if (slots_[i].key == key) break;
    if (!slots_[i].used) return;
    // Backward shift: a later slot of the probe run moves into the hole unless its home lies
    // cyclically in (hole, slot], where the hole would come before its home.
    for (std::size_t j = (i + 1) & mask(); slots_[j].used; j = (j + 1) & mask()) {
      if (((j - home(slots_[j].key)) & mask()) >= ((j - i) & mask())) {
        slots_[i] = slots_[j];
        i = j;
      }
    }
    slots_[i].used = false;
    --size_;
  }
  std::size_t size() const { return size_; }

 private:
  struct Slot {
    cache::QuadKey key;
    Pending value;
    bool used = false;
  };
  std::size_t mask() const { return slots_.size() - 1; }
  std::size_t home(const cache::QuadKey& key) const {
    return static_cast<std::size_t>(cache::quad_key_hash(key)) & mask();
  }
  void grow() {
    std::vector<Slot> old(2 * slots_.size());
    old.swap(slots_);
    size_ = 0;
    for (const Slot& s : old)
      if (s.used) (*this)[s.key] = s.value;
  }

  std::vector<Slot> slots_;
  std::size_t size_ = 0;
};

}  // namespace blursim::pipeline::timed
