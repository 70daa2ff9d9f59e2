#pragma once
// Exact checkpoint / restart. The file holds the dynamic state of a World (particle arrays with the
// forces of the last step, neighbour lists with their contact history, wall contact history, wall
// motion and loads, clump body states, clock and time step) so that a restored world continues bit
// for bit like the original at the same thread count. The engine has no random generator of its
// own; a caller's (an inserter's) travels in the extras.
//
// The set-up (materials, contact model, walls, settings) is not rebuilt from the file: restore into
// a world configured the same way (the same YAML), which is checked where a mismatch would make the
// state meaningless (material names, contact composition, wall kinds, order and shape, clump count).
// Walls that moved are re-posed rigidly from their set-up pose: exact for walls at rest and for
// walls placed from outside (Wall::set_pose, whose geometry is a function of the pose), to
// round-off for other moved ones.
//
// Layout: "RGLTCKPT" | u32 version | u32 byte-order tag | u64 payload bytes | payload | u64
// FNV-1a of the payload. Native byte order; a file from a foreign-endian host is refused.
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>

namespace regolith {

class World;

// Unreadable, truncated, corrupted or mismatched checkpoint; what() names file and reason.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Caller state that travels with the world (e.g. an inserter's RNG, the config text), by name.
using CheckpointExtras = std::map<std::string, std::string>;

struct CheckpointInfo {
  std::uint32_t version = 0;
  double time = 0;
  std::uint64_t steps = 0;
  std::size_t particles = 0;
  int threads = 0;  // thread count of the saving run: bit-identity needs the same
};

// 2: the threads' row partition (PART) follows the neighbour list; 3: the particles' next id
// follows their ids (ids stay unique after removals); 4: clumps carry their composition
// (templates, each body's template and member ids), so a world configured without them (its
// materials and walls only) takes them back. Versions 1 to 3 still load.
constexpr std::uint32_t kCheckpointVersion = 4;

// The world must be initialised. Written to path + ".tmp" and renamed, so a crash mid-write
// never leaves a broken checkpoint under the final name.
void save_checkpoint(const World& w, const std::string& path, const CheckpointExtras& extras = {});

// w: configured like the saving world (its particles are replaced; its clumps may be left out
// when the file is of version 4 or later). Initialises w. After a
// CheckpointError about the file w is untouched; after one about a mismatch it may be half restored.
CheckpointInfo restore_checkpoint(World& w, const std::string& path, CheckpointExtras* extras = nullptr);

// Header and clock only, without touching a world (for listings and sanity checks).
CheckpointInfo read_checkpoint_info(const std::string& path);

}  // namespace regolith
