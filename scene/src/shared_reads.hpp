#pragma once
// What the parser reads from a motion's file once per scene and shares among the bodies (and the
// camera) that name the same file: a glTF model, a trajectory's rows, the keyframe track made of
// them. A file named by ten bodies is then one file's worth of memory and one read, not ten: the
// policy's limits are per file, and a limit multiplied by the bodies that share a file bounded
// nothing (10 bodies × one 10^6-row TUM file took 3.8 GB). Private to the scene library.
#include <sys/stat.h>

#include <cstdint>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <utility>

namespace dqanim::scene::parsing {

/// A file by identity (device and inode), not by spelling: "a.tum", "./a.tum" and a link to it
/// are one file.
struct FileIdentity {
  std::uint64_t device = 0;
  std::uint64_t inode = 0;
  auto operator<=>(const FileIdentity&) const = default;
};

/// The identity of the file at `path` (links followed); empty when it cannot be stat()ed (the
/// read that follows names the problem).
inline std::optional<FileIdentity> fileIdentity(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return std::nullopt;
  return FileIdentity{static_cast<std::uint64_t>(st.st_dev), static_cast<std::uint64_t>(st.st_ino)};
}

/// Values read from files, by key, kept while their bytes together fit `budget_bytes`: keeping a
/// value beyond it drops the oldest ones first (a later body naming a dropped file reads it
/// again), so the cache itself never holds more than one budget — and a scene whose bodies name
/// one file at a time holds one file at a time, as before.
template <class Key, class Value>
class SharedReads {
 public:
  explicit SharedReads(std::uint64_t budget_bytes) : budget_bytes_(budget_bytes) {}

  /// The value kept for `key`, or null.
  std::shared_ptr<const Value> find(const Key& key) const {
    const auto it = values_.find(key);
    return it == values_.end() ? nullptr : it->second.value;
  }

  /// Keeps `value` for `key`, counted as `bytes`; returns it.
  std::shared_ptr<const Value> keep(const Key& key, std::shared_ptr<const Value> value,
                                    std::uint64_t bytes) {
    while (!order_.empty() && held_bytes_ + bytes > budget_bytes_) {
      const auto oldest = values_.find(order_.front());
      held_bytes_ -= oldest->second.bytes;
      values_.erase(oldest);
      order_.pop_front();
    }
    if (held_bytes_ + bytes > budget_bytes_) return value;  // alone beyond the budget: not kept
    values_[key] = Entry{value, bytes};
    order_.push_back(key);
    held_bytes_ += bytes;
    return value;
  }

 private:
  struct Entry {
    std::shared_ptr<const Value> value;
    std::uint64_t bytes = 0;
  };
  std::uint64_t budget_bytes_;
  std::uint64_t held_bytes_ = 0;
  std::map<Key, Entry> values_;
  std::deque<Key> order_;  ///< the keys in the order they were kept, oldest first
};

}  // namespace dqanim::scene::parsing
