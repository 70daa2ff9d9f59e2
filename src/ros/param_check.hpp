#pragma once
// Unknown ROS parameters are errors: a node reads its settings from its private namespace, and a
// parameter there that the node never reads (a typo in a launch file or in a YAML loaded with
// <rosparam>) would otherwise be silently ignored. These helpers let any node refuse to start
// with the misspelt name in the message:
//
//   ParamSource params(private_nh);          // read every setting through it ...
//   XmlRpc::XmlRpcValue v;
//   if (params.get("aor/particles", v)) ...
//   params.check_all_read("calibration_node");  // ... then: throws naming each unknown one
//
// or, for a node that reads its parameters some other way, with the list of what it reads:
//
//   check_known_parameters(private_nh, {"frame_id", "wheel/radius", "wheel/parameters"});
//
// A parameter is known when it is one of the keys, lies below one (a map the node reads as a whole,
// such as aor/parameters, whose entries the node checks itself), or is a namespace above one (an
// empty map).
#include <ros/node_handle.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace regolith::ros_interface {

// The names in `server_names` (absolute, as ros::param::getParamNames gives them) below the
// namespace `ns` (absolute, e.g. "/calibration_node") that are not known, relative to ns, sorted.
std::vector<std::string> unknown_parameters(const std::vector<std::string>& server_names, const std::string& ns,
                                            const std::set<std::string>& known);

// The known key nearest to `name` by edit distance, or "" when none is close (a typo, not another
// parameter).
std::string closest_parameter(const std::string& name, const std::set<std::string>& known);

// "~aor/partcles: unknown parameter of calibration_node (did you mean ~aor/particles?)", one
// clause per unknown name; "" when `unknown` is empty.
std::string unknown_parameters_message(const std::vector<std::string>& unknown, const std::set<std::string>& known,
                                       const std::string& node_name);

// Throws std::invalid_argument with unknown_parameters_message when a parameter under
// private_nh's namespace is not known; also when the parameter server cannot be asked.
void check_known_parameters(const ros::NodeHandle& private_nh, const std::set<std::string>& known,
                            const std::string& node_name);

// Reads parameters of one namespace and remembers every key asked for, so that the check needs no
// second list of names to keep in step with the reader.
class ParamSource {
 public:
  explicit ParamSource(ros::NodeHandle nh) : nh_(std::move(nh)) {}

  // The value of `key` (relative to the namespace); false when it is not set. Notes the key.
  bool get(const std::string& key, XmlRpc::XmlRpcValue& value) const;
  // Notes a key the node accepts without reading it here.
  void note(const std::string& key) const;
  std::set<std::string> keys_read() const;
  const ros::NodeHandle& handle() const { return nh_; }

  // check_known_parameters with the keys read so far.
  void check_all_read(const std::string& node_name) const;

 private:
  ros::NodeHandle nh_;
  mutable std::mutex m_;
  mutable std::set<std::string> read_;
};

}  // namespace regolith::ros_interface
