#include "fleet_mapping/common/param_source.h"

#include <yaml-cpp/yaml.h>

#include <sstream>

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {

struct YamlParamSource::Impl {
  YAML::Node root;
  std::string source;

  // The node at a '/'-separated key, or an invalid node.
  YAML::Node find(const std::string& key) const {
    YAML::Node n = YAML::Clone(root);
    std::stringstream ss(key);
    std::string part;
    while (std::getline(ss, part, '/')) {
      if (part.empty()) continue;
      if (!n.IsMap() || !n[part]) return YAML::Node(YAML::NodeType::Undefined);
      n = n[part];
    }
    return n;
  }

  template <class T>
  bool scalar(const std::string& key, T& v, const char* expected) const {
    const YAML::Node n = find(key);
    if (!n.IsDefined() || n.IsNull()) return false;
    if (!n.IsScalar() || !YAML::convert<T>::decode(n, v))
      throw SettingsError(key + ": expected " + expected + " (" + source + " line " +
                          std::to_string(n.Mark().line + 1) + ")");
    return true;
  }

  template <class T>
  bool sequence(const std::string& key, std::vector<T>& v, const char* expected) const {
    const YAML::Node n = find(key);
    if (!n.IsDefined() || n.IsNull()) return false;
    std::vector<T> out;
    if (!n.IsSequence()) throw SettingsError(key + ": expected a list of " + expected + " (" + source + ")");
    for (const auto& item : n) {
      T x;
      if (!item.IsScalar() || !YAML::convert<T>::decode(item, x))
        throw SettingsError(key + ": expected a list of " + expected + " (" + source + ")");
      out.push_back(x);
    }
    v = out;
    return true;
  }
};

YamlParamSource::YamlParamSource(Impl* impl) : impl_(impl) {}
YamlParamSource::YamlParamSource(const YamlParamSource& other) : impl_(new Impl(*other.impl_)) {}
YamlParamSource::~YamlParamSource() { delete impl_; }

YamlParamSource YamlParamSource::fromFile(const std::string& path) {
  try {
    return YamlParamSource(new Impl{YAML::LoadFile(path), path});
  } catch (const YAML::Exception& e) {
    throw SettingsError(path + ": " + e.what());
  }
}

YamlParamSource YamlParamSource::fromText(const std::string& text) {
  try {
    return YamlParamSource(new Impl{YAML::Load(text), "(text)"});
  } catch (const YAML::Exception& e) {
    throw SettingsError(std::string("(text): ") + e.what());
  }
}

bool YamlParamSource::get(const std::string& k, double& v) const { return impl_->scalar(k, v, "a number"); }
bool YamlParamSource::get(const std::string& k, int& v) const { return impl_->scalar(k, v, "an integer"); }
bool YamlParamSource::get(const std::string& k, bool& v) const { return impl_->scalar(k, v, "true or false"); }
bool YamlParamSource::get(const std::string& k, std::string& v) const { return impl_->scalar(k, v, "a string"); }
bool YamlParamSource::get(const std::string& k, std::vector<double>& v) const {
  return impl_->sequence(k, v, "numbers");
}
bool YamlParamSource::get(const std::string& k, std::vector<std::string>& v) const {
  return impl_->sequence(k, v, "strings");
}

}  // namespace fleet_mapping
