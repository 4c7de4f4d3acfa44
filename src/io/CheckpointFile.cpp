#include "io/CheckpointFile.h"

#include <cstring>
#include <fstream>
#include <iterator>

#include "io/AtomicFile.h"

namespace fibermps {
namespace {

constexpr char kMagic[8] = {'F', 'M', 'P', 'S', 'C', 'K', 'P', 'T'};
constexpr std::uint32_t kByteOrderMark = 0x01020304;
constexpr std::size_t kHeaderSize = 32;

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t hash = 14695981039346656037ULL;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ULL;
  }
  return hash;
}

template <class T>
void append(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

template <class T>
T read(const std::string& bytes, std::size_t offset) {
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof value);
  return value;
}

}  // namespace

bool writeCheckpointFile(const std::string& path, const std::string& payload) {
  std::string file(kMagic, sizeof kMagic);
  append(file, kCheckpointFormatVersion);
  append(file, kByteOrderMark);
  append(file, static_cast<std::uint64_t>(payload.size()));
  append(file, fnv1a(payload));
  file += payload;
  return writeFileAtomically(path, file);
}

bool readCheckpointFile(const std::string& path, std::string& payload, std::string& problem) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    problem = path + ": cannot open the checkpoint";
    return false;
  }
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (file.size() < sizeof kMagic || std::memcmp(file.data(), kMagic, sizeof kMagic) != 0) {
    problem = path + ": not a fibermps checkpoint (it does not start with FMPSCKPT)";
    return false;
  }
  if (file.size() < kHeaderSize) {
    problem = path + ": truncated checkpoint (" + std::to_string(file.size()) + " bytes, the header alone is " +
              std::to_string(kHeaderSize) + ")";
    return false;
  }
  const auto version = read<std::uint32_t>(file, 8);
  if (version != kCheckpointFormatVersion) {
    problem = path + ": checkpoint format version " + std::to_string(version) + ", this fibermps reads version " +
              std::to_string(kCheckpointFormatVersion);
    return false;
  }
  if (read<std::uint32_t>(file, 12) != kByteOrderMark) {
    problem = path + ": checkpoint written on a machine of another byte order";
    return false;
  }
  const auto length = read<std::uint64_t>(file, 16);
  if (file.size() - kHeaderSize != length) {
    problem = path + ": " + (file.size() - kHeaderSize < length ? "truncated" : "overlong") + " checkpoint (" +
              std::to_string(file.size() - kHeaderSize) + " bytes of state, the header says " +
              std::to_string(length) + ")";
    return false;
  }
  payload = file.substr(kHeaderSize);
  if (fnv1a(payload) != read<std::uint64_t>(file, 24)) {
    problem = path + ": corrupt checkpoint (the checksum of its state does not match the header)";
    return false;
  }
  return true;
}

}  // namespace fibermps
