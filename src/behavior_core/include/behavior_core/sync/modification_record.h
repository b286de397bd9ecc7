#pragma once
// Last-writer-wins registers for bidirectional fields. Stamps are kept in the local clock; a peer's
// stamps are mapped into it through that peer's clock offset before they are compared or stored.

#include <cstdint>

namespace behavior_core::sync {

struct ModificationRecord {
  std::uint64_t writer = 0;
  std::uint32_t number = 0;
  double stamp = 0.0;  // seconds, local clock

  bool operator==(const ModificationRecord& other) const { return writer == other.writer && number == other.number; }
  bool operator!=(const ModificationRecord& other) const { return !(*this == other); }
};

// The record a local write by writer leaves after current.
inline ModificationRecord nextRecord(const ModificationRecord& current, std::uint64_t writer, double now) {
  return {writer, current.number + 1, now};
}

// True when incoming (already mapped to the local clock) beats current: a higher number wins; an equal
// number goes to the later stamp; an exact tie to the higher writer id, so every replica agrees.
inline bool incomingWins(const ModificationRecord& incoming, const ModificationRecord& current) {
  if (incoming.number != current.number) return incoming.number > current.number;
  if (incoming.writer == current.writer) return false;  // the same write seen again
  if (incoming.stamp != current.stamp) return incoming.stamp > current.stamp;
  return incoming.writer > current.writer;
}

}  // namespace behavior_core::sync
