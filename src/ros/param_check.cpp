#include "param_check.hpp"

#include <algorithm>
#include <stdexcept>

namespace regolith::ros_interface {
namespace {

bool below(const std::string& name, const std::string& key) {
  return name.size() > key.size() && name.compare(0, key.size(), key) == 0 && name[key.size()] == '/';
}

bool known_name(const std::string& name, const std::set<std::string>& known) {
  if (known.count(name)) return true;
  // Below a key (an entry of a map the node reads whole), or above one (an empty map).
  for (const std::string& k : known)
    if (below(name, k) || below(k, name)) return true;
  return false;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace

std::vector<std::string> unknown_parameters(const std::vector<std::string>& server_names, const std::string& ns,
                                            const std::set<std::string>& known) {
  std::string prefix = ns;
  if (prefix.empty() || prefix.back() != '/') prefix += '/';
  std::vector<std::string> out;
  for (const std::string& full : server_names) {
    if (full.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string name = full.substr(prefix.size());
    if (!name.empty() && !known_name(name, known)) out.push_back(name);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::string closest_parameter(const std::string& name, const std::set<std::string>& known) {
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const std::string& k : known) {
    const std::size_t d = edit_distance(name, k);
    if (d < best_d) {
      best_d = d;
      best = k;
    }
  }
  // A typo: a few characters off, relative to the length of the name.
  const std::size_t allowed = std::max<std::size_t>(2, name.size() / 4);
  return best_d <= allowed ? best : std::string();
}

std::string unknown_parameters_message(const std::vector<std::string>& unknown, const std::set<std::string>& known,
                                       const std::string& node_name) {
  std::string m;
  for (const std::string& u : unknown) {
    if (!m.empty()) m += "; ";
    m += "~" + u + ": unknown parameter of " + node_name;
    const std::string near = closest_parameter(u, known);
    if (!near.empty()) m += " (did you mean ~" + near + "?)";
  }
  return m;
}

void check_known_parameters(const ros::NodeHandle& private_nh, const std::set<std::string>& known,
                            const std::string& node_name) {
  std::vector<std::string> names;
  if (!private_nh.getParamNames(names))
    throw std::invalid_argument(node_name + ": cannot list the parameters of " + private_nh.getNamespace() +
                                " to check them");
  const std::vector<std::string> unknown = unknown_parameters(names, private_nh.getNamespace(), known);
  if (!unknown.empty()) throw std::invalid_argument(unknown_parameters_message(unknown, known, node_name));
}

bool ParamSource::get(const std::string& key, XmlRpc::XmlRpcValue& value) const {
  note(key);
  return nh_.hasParam(key) && nh_.getParam(key, value);
}

void ParamSource::note(const std::string& key) const {
  std::lock_guard<std::mutex> l(m_);
  read_.insert(key);
}

std::set<std::string> ParamSource::keys_read() const {
  std::lock_guard<std::mutex> l(m_);
  return read_;
}

void ParamSource::check_all_read(const std::string& node_name) const {
  check_known_parameters(nh_, keys_read(), node_name);
}

}  // namespace regolith::ros_interface
