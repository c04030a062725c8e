#include "models/cache/key_index.hpp"

#include <algorithm>
#include <bit>

#include "models/common/errors.hpp"

namespace blursim::cache {

KeyIndex::KeyIndex(std::uint32_t max_entries) {
  // At least twice the entries keeps linear probes short (expected < 2.5 slots on a miss).
  const std::uint64_t size =
      std::max<std::uint64_t>(2, std::bit_ceil(2 * std::uint64_t{max_entries}));
  if (size > (std::uint64_t{1} << 32)) throw InternalError("KeyIndex: too many entries");
  slots_.assign(static_cast<std::size_t>(size), empty);
  mask_ = static_cast<std::size_t>(size - 1);
  shift_ = static_cast<unsigned>(32 - std::countr_zero(size));
}

void KeyIndex::insert(std::uint64_t hash, std::uint32_t entry) {
  const auto tag = static_cast<std::uint32_t>(hash >> 32);
  std::size_t slot = home(tag);
  while (slots_[slot] != empty) slot = (slot + 1) & mask_;
  slots_[slot] = (std::uint64_t{tag} << 32) | entry;
}

void KeyIndex::erase(std::uint64_t hash, std::uint32_t entry) {
  std::size_t hole = home(static_cast<std::uint32_t>(hash >> 32));
  while (static_cast<std::uint32_t>(slots_[hole]) != entry) {
    if (slots_[hole] == empty) throw InternalError("KeyIndex::erase: entry not in the index");
    hole = (hole + 1) & mask_;
  }
  // Backward shift: pull later members of the probe run into the hole unless that would put
  // them before their home slot (cyclic distances, so the run may wrap around the table).
  for (std::size_t slot = (hole + 1) & mask_; slots_[slot] != empty; slot = (slot + 1) & mask_) {
    const std::size_t own_home = home(static_cast<std::uint32_t>(slots_[slot] >> 32));
    if (((slot - own_home) & mask_) >= ((slot - hole) & mask_)) {
      slots_[hole] = slots_[slot];
      hole = slot;
    }
  }
  slots_[hole] = empty;
}

}  // namespace blursim::cache
