#pragma once
// The checkpoint file: a 32-byte header, then the run's state (core/StateStream bytes).
// Header: "FMPSCKPT", the format version, a byte-order mark, the payload's length and
// its FNV-1a 64 checksum. Written under a temporary name and renamed, so a crash while
// writing leaves the previous checkpoint whole.
#include <cstdint>
#include <string>

namespace fibermps {

// Bump when the state layout changes: an older file is then refused by name.
constexpr std::uint32_t kCheckpointFormatVersion = 3;

// False when the file cannot be written (the previous one, if any, is untouched).
bool writeCheckpointFile(const std::string& path, const std::string& payload);
// The payload of a checkpoint written by writeCheckpointFile; false with a one-line
// reason when the file is missing, not a checkpoint, of another format version,
// truncated or corrupt.
bool readCheckpointFile(const std::string& path, std::string& payload, std::string& problem);

}  // namespace fibermps
