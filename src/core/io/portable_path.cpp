#include "io/portable_path.hpp"

#include <filesystem>
#include <system_error>

namespace fs = std::filesystem;

namespace regolith {

std::string path_relative_to(const std::string& target, const std::string& base_dir) {
  if (target.empty()) return target;
  std::string path = target, fragment;
  const auto hash = target.find('#');
  if (hash != std::string::npos) {
    path = target.substr(0, hash);
    fragment = target.substr(hash);
  }
  std::error_code ec;
  if (path.empty() || !fs::exists(path, ec)) return target;
  const fs::path t = fs::absolute(path, ec).lexically_normal();
  if (ec) return target;
  const fs::path b = fs::absolute(base_dir.empty() ? "." : base_dir, ec).lexically_normal();
  if (ec) return target;
  fs::path rel = t.lexically_relative(b);
  if (rel.empty()) return target;  // no relative form (another root): keep what was given
  return rel.generic_string() + fragment;
}

std::string path_relative_to_file_of(const std::string& target, const std::string& file) {
  return path_relative_to(target, fs::path(file).parent_path().string());
}

std::string path_from_file_of(const std::string& path, const std::string& file) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  const fs::path beside = fs::path(file).parent_path() / path;
  std::error_code ec;
  return fs::exists(beside, ec) ? beside.lexically_normal().string() : path;
}

}  // namespace regolith
