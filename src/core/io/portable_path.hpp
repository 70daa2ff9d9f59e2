#pragma once
// Paths written into result files: relative to the folder of the file that names them, so that a
// results folder says nothing of the machine it was made on and still resolves where it lies
// (a run's runs.csv is "runs.csv", a recording set in the package is
// "../../data/recordings/fjs1-aor/manifest.yaml" from out/cal/material.yaml).
#include <string>

namespace regolith {

// `target` relative to the folder `base_dir` (both made absolute against the current folder
// first, then compared lexically); an optional "#fragment" (a recording id) is kept as it is. A
// target that names no existing file or folder ("request", an empty string) is returned as given.
std::string path_relative_to(const std::string& target, const std::string& base_dir);
// The same relative to the folder that holds `file`.
std::string path_relative_to_file_of(const std::string& target, const std::string& file);
// The reverse, for a path read from `file`: a relative path that names a file or folder beside
// `file` (from the folder that holds it) as that path, lexically normalised; an absolute one, or
// one that names nothing there, as given.
std::string path_from_file_of(const std::string& path, const std::string& file);

}  // namespace regolith
