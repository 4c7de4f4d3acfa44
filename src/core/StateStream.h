#pragma once
// The bytes of a run's state, for checkpoints: each part of a run writes what it needs to
// continue exactly where it was (saveState) and reads it back in the same order
// (loadState). Values are stored as their in-memory bytes (this machine's doubles and
// byte order; io/CheckpointFile checks the file was written by such a machine). Each
// part opens with a tag, so a reader that gets out of step says where.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/Vec2.h"

namespace fibermps {

// A checkpoint that does not hold what the run needs (truncated, another scene, out of
// step); the message says what was expected where.
struct StateError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

template <class T>
constexpr bool kStoredAsBytes = std::is_trivially_copyable_v<T> || std::is_same_v<T, Vec2>;

class StateWriter {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(kStoredAsBytes<T>);
    append(&value, sizeof(T));
  }
  template <class T>
  void putList(const std::vector<T>& values) {
    static_assert(kStoredAsBytes<T>);
    put<std::uint64_t>(values.size());
    append(values.data(), values.size() * sizeof(T));
  }
  void putText(const std::string& text) {
    put<std::uint64_t>(text.size());
    append(text.data(), text.size());
  }
  void tag(const char* name) { putText(name); }
  const std::string& bytes() const { return bytes_; }

 private:
  void append(const void* data, std::size_t size) {
    bytes_.append(static_cast<const char*>(data), size);
  }
  std::string bytes_;
};

class StateReader {
 public:
  explicit StateReader(std::string_view bytes) : bytes_(bytes) {}
  template <class T>
  void get(T& value) {
    static_assert(kStoredAsBytes<T>);
    take(&value, sizeof(T), "a value");
  }
  template <class T>
  T get() {
    T value{};
    get(value);
    return value;
  }
  template <class T>
  void getList(std::vector<T>& values) {
    static_assert(kStoredAsBytes<T>);
    const std::uint64_t count = get<std::uint64_t>();
    if (count > (bytes_.size() - offset_) / sizeof(T))
      throw StateError("checkpoint ends inside a list of " + std::to_string(count) + " values at byte " +
                       std::to_string(offset_));
    values.resize(count);
    take(values.data(), count * sizeof(T), "a list");
  }
  void getText(std::string& text) {
    const std::uint64_t size = get<std::uint64_t>();
    if (size > bytes_.size() - offset_)
      throw StateError("checkpoint ends inside a text of " + std::to_string(size) + " bytes at byte " +
                       std::to_string(offset_));
    text.assign(bytes_.data() + offset_, size);
    offset_ += size;
  }
  // Throws unless the next part is `name`.
  void expectTag(const char* name) {
    const std::size_t at = offset_;
    std::string found;
    try {
      getText(found);
    } catch (const StateError&) {
      found = "(nothing)";
    }
    if (found != name)
      throw StateError(std::string("checkpoint out of step at byte ") + std::to_string(at) + ": expected the \"" +
                       name + "\" part, found \"" + found.substr(0, 40) + "\"");
  }
  bool atEnd() const { return offset_ == bytes_.size(); }
  std::size_t offset() const { return offset_; }

 private:
  void take(void* data, std::size_t size, const char* what) {
    if (size > bytes_.size() - offset_)
      throw StateError(std::string("checkpoint ends early: ") + what + " of " + std::to_string(size) +
                       " bytes at byte " + std::to_string(offset_) + " of " + std::to_string(bytes_.size()));
    if (size) std::memcpy(data, bytes_.data() + offset_, size);
    offset_ += size;
  }
  std::string_view bytes_;
  std::size_t offset_ = 0;
};

}  // namespace fibermps
