#include "io/atomic_file.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace regolith {

void write_file_atomically(const std::string& path, const std::string& text, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path p(path);
  if (p.has_parent_path()) fs::create_directories(p.parent_path(), ec);
  // (the process id in the name: two processes writing one path never share a temporary file)
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream f(tmp, std::ios::trunc);
    if (!f) throw std::runtime_error(what + ": cannot write '" + path + "'");
    f << text << "\n";
    f.close();
    if (!f) throw std::runtime_error(what + ": write to '" + path + "' failed");
  }
  fs::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(what + ": cannot replace '" + path + "': " + ec.message());
}

}  // namespace regolith
