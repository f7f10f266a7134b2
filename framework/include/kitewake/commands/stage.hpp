#pragma once
// How far a command's engine goes: `check` validates and constructs
// everything (settings, components, data files, the NLP) and returns before
// the first expensive step; `run` goes on to compute and write. One code path
// serves both, so `kitewake check` cannot pass a file the command rejects.

namespace kitewake {

enum class Stage { check, run };

}  // namespace kitewake
