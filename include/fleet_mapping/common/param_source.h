#pragma once
// Where settings come from: the ROS parameter server in nodes, a YAML file in tests and tools. Settings
// readers are written once against this interface. Keys are '/'-separated ("camera/width").
#include <cmath>
#include <string>
#include <vector>

namespace fleet_mapping {

class ParamSource {
 public:
  virtual ~ParamSource() = default;
  // Each returns false when the key is absent and throws SettingsError when it has the wrong type.
  virtual bool get(const std::string& key, double& v) const = 0;
  virtual bool get(const std::string& key, int& v) const = 0;
  virtual bool get(const std::string& key, bool& v) const = 0;
  virtual bool get(const std::string& key, std::string& v) const = 0;
  virtual bool get(const std::string& key, std::vector<double>& v) const = 0;
  virtual bool get(const std::string& key, std::vector<std::string>& v) const = 0;

  // Reads key into v when present; v keeps its default otherwise.
  template <class T>
  void read(const std::string& key, T& v) const {
    get(key, v);
  }
  void read(const std::string& key, uint64_t& v) const {
    int i;
    if (get(key, i)) v = static_cast<uint64_t>(i);
  }
  // An angle given in degrees under key into radians (kept when absent).
  void readDegrees(const std::string& key, double& radians) const {
    double deg;
    if (get(key, deg)) radians = deg * M_PI / 180.0;
  }
};

// A YAML file (or text) as a ParamSource; the top-level mapping is the private namespace.
class YamlParamSource : public ParamSource {
 public:
  static YamlParamSource fromFile(const std::string& path);  // throws SettingsError if unreadable
  static YamlParamSource fromText(const std::string& text);
  YamlParamSource(const YamlParamSource& other);
  ~YamlParamSource() override;

  bool get(const std::string& key, double& v) const override;
  bool get(const std::string& key, int& v) const override;
  bool get(const std::string& key, bool& v) const override;
  bool get(const std::string& key, std::string& v) const override;
  bool get(const std::string& key, std::vector<double>& v) const override;
  bool get(const std::string& key, std::vector<std::string>& v) const override;

 private:
  struct Impl;
  explicit YamlParamSource(Impl* impl);
  Impl* impl_;
};

}  // namespace fleet_mapping
