#pragma once
// Writing a text file so that readers never see half of it: write PATH.tmpPID, then rename.
#include <string>

namespace regolith {

// Creates the parent folders, writes text plus a newline to path + ".tmp<pid>" and renames it over
// path. Throws std::runtime_error prefixed with `what` ("material YAML: cannot write 'x'").
void write_file_atomically(const std::string& path, const std::string& text, const std::string& what);

}  // namespace regolith
