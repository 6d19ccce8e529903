#include "base/yaml_input.hpp"

#include <filesystem>
#include <ios>
#include <set>

#include "rbfnav/base/error.hpp"

namespace rbfnav {

namespace {

// yaml-cpp keeps both entries of a key given twice, and a lookup sees one
// of them (the experiment files took the last, the ROS files the first):
// refused at the second, everywhere in the file.
void refuse_duplicate_keys(const std::string& path, const YAML::Node& node) {
  if (node.IsMap()) {
    std::set<std::string> seen;
    for (const auto& p : node) {
      if (p.first.IsScalar() && !seen.insert(p.first.Scalar()).second)
        throw InputError(path, yaml_line(p.first), "key '" + p.first.Scalar() + "' given twice");
      refuse_duplicate_keys(path, p.second);
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) refuse_duplicate_keys(path, item);
  }
}

}  // namespace

YAML::Node load_yaml_file(const std::string& path) {
  if (std::filesystem::is_directory(path)) throw InputError(path, 0, "a folder, not a YAML file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path, 0, "cannot read the file");
  } catch (const YAML::ParserException& e) {
    throw InputError(path, e.mark.line + 1, "not valid YAML: " + e.msg);
  } catch (const std::ios_base::failure& e) {  // a read that fails midway
    throw InputError(path, 0, std::string("cannot read the file: ") + e.what());
  }
  refuse_duplicate_keys(path, root);
  return root;
}

std::string yaml_scalar(const std::string& path, const YAML::Node& n, const std::string& what) {
  if (!n.IsScalar()) throw InputError(path, yaml_line(n), what + " must be a single value");
  return n.Scalar();
}

}  // namespace rbfnav
