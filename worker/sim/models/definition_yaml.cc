#include "worker/sim/models/definition_yaml.h"

#include <cmath>
#include <functional>
#include <map>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/text/suggest.h"
#include "worker/sim/models/expression.h"
#include "yaml-cpp/yaml.h"

namespace sprung::sim {
namespace {

// Walks one document, remembering the first error (later reads are skipped).
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  const absl::Status& status() const { return status_; }

  // Calls `field(key, value, path)` for each entry of the map `node`, after checking every key
  // is in `known`.
  void Map(const YAML::Node& node, const std::string& path, const std::vector<std::string>& known,
           const std::function<void(const std::string&, const YAML::Node&, const std::string&)>&
               field) {
    if (!ok()) return;
    if (!node.IsMap()) return Fail(node, path, "expected a map");
    for (const auto& entry : node) {
      const std::string key = entry.first.as<std::string>();
      bool found = false;
      for (const std::string& k : known) found |= k == key;
      if (!found) {
        return Fail(entry.first, path, text::UnknownNameMessage("field", key, known));
      }
      field(key, entry.second, Join(path, key));
      if (!ok()) return;
    }
  }

  void List(const YAML::Node& node, const std::string& path,
            const std::function<void(const YAML::Node&, const std::string&)>& item) {
    if (!ok() || node.IsNull()) return;
    if (!node.IsSequence()) return Fail(node, path, "expected a list");
    for (std::size_t i = 0; i < node.size() && ok(); ++i) {
      item(node[i], absl::StrCat(path, "[", i, "]"));
    }
  }

  // A scalar's text ("" for null): names, and the expressions defined_topology.h parses.
  std::string Text(const YAML::Node& node, const std::string& path) {
    if (!ok() || node.IsNull()) return "";
    if (!node.IsScalar()) {
      Fail(node, path, "expected a value");
      return "";
    }
    return node.Scalar();
  }

  double Number(const YAML::Node& node, const std::string& path) {
    const std::string text = Text(node, path);
    if (!ok() || text.empty()) return 0.0;
    double value = 0.0;
    if (!PlainNumber(text, &value)) {
      Fail(node, path, absl::StrCat("'", text, "' is not a finite number"));
    }
    return value;
  }

  std::vector<std::string> Texts(const YAML::Node& node, const std::string& path) {
    std::vector<std::string> out;
    List(node, path, [&](const YAML::Node& item, const std::string& at) {
      out.push_back(Text(item, at));
    });
    return out;
  }

 private:
  bool ok() const { return status_.ok(); }
  static std::string Join(const std::string& path, const std::string& key) {
    return path.empty() ? key : absl::StrCat(path, ".", key);
  }
  void Fail(const YAML::Node& node, const std::string& path, const std::string& what) {
    if (!ok()) return;
    const YAML::Mark mark = node.Mark();
    status_ = absl::InvalidArgumentError(absl::StrCat(
        source_, ":", mark.line + 1, ":", mark.column + 1, ": ", path.empty() ? "" : path + ": ",
        what));
  }

  std::string source_;
  absl::Status status_;
};

DefinitionOutput ReadOutput(Reader& r, const YAML::Node& node, const std::string& path) {
  DefinitionOutput out;
  r.Map(node, path,
        {"name", "description", "point", "body", "connection", "input", "direction", "quantity",
         "scale", "element", "terms"},
        [&](const std::string& key, const YAML::Node& v, const std::string& at) {
          if (key == "name") out.name = r.Text(v, at);
          if (key == "description") out.description = r.Text(v, at);
          if (key == "point") out.point = r.Text(v, at);
          if (key == "body") out.body = r.Text(v, at);
          if (key == "connection") out.connection = r.Text(v, at);
          if (key == "input") out.input = r.Text(v, at);
          if (key == "direction") out.direction = r.Text(v, at);
          if (key == "quantity") out.quantity = r.Text(v, at);
          if (key == "scale") out.scale = r.Number(v, at);
          if (key == "element") out.element = r.Text(v, at);
          if (key == "terms") {
            r.List(v, at, [&](const YAML::Node& t, const std::string& t_at) {
              out.terms.push_back(ReadOutput(r, t, t_at));
            });
          }
        });
  return out;
}

ModelDefinition Read(Reader& r, const YAML::Node& root) {
  ModelDefinition d;
  r.Map(root, "",
        {"name", "description", "parameters", "bodies", "inputs", "connections", "outputs"},
        [&](const std::string& key, const YAML::Node& v, const std::string& at) {
          if (key == "name") d.name = r.Text(v, at);
          if (key == "description") d.description = r.Text(v, at);
          if (key == "parameters") {
            r.List(v, at, [&](const YAML::Node& n, const std::string& p_at) {
              DefinitionParameter& p = d.parameters.emplace_back();
              r.Map(n, p_at, {"name", "unit", "description", "default", "min", "max"},
                    [&](const std::string& k, const YAML::Node& x, const std::string& x_at) {
                      if (k == "name") p.name = r.Text(x, x_at);
                      if (k == "unit") p.unit = r.Text(x, x_at);
                      if (k == "description") p.description = r.Text(x, x_at);
                      if (k == "default") p.default_value = r.Number(x, x_at);
                      if (k == "min") p.min = r.Number(x, x_at);
                      if (k == "max") p.max = r.Number(x, x_at);
                    });
            });
          }
          if (key == "bodies") {
            r.List(v, at, [&](const YAML::Node& n, const std::string& b_at) {
              DefinitionBody& b = d.bodies.emplace_back();
              r.Map(n, b_at, {"name", "mass", "dofs", "ixx", "iyy", "izz", "points"},
                    [&](const std::string& k, const YAML::Node& x, const std::string& x_at) {
                      if (k == "name") b.name = r.Text(x, x_at);
                      if (k == "mass") b.mass = r.Text(x, x_at);
                      if (k == "dofs") b.dofs = r.Texts(x, x_at);
                      if (k == "ixx") b.ixx = r.Text(x, x_at);
                      if (k == "iyy") b.iyy = r.Text(x, x_at);
                      if (k == "izz") b.izz = r.Text(x, x_at);
                      if (k != "points") return;
                      r.List(x, x_at, [&](const YAML::Node& pn, const std::string& p_at) {
                        DefinitionPoint& p = b.points.emplace_back();
                        r.Map(pn, p_at, {"name", "x", "y", "z"},
                              [&](const std::string& pk, const YAML::Node& y,
                                  const std::string& y_at) {
                                if (pk == "name") p.name = r.Text(y, y_at);
                                if (pk == "x") p.x = r.Text(y, y_at);
                                if (pk == "y") p.y = r.Text(y, y_at);
                                if (pk == "z") p.z = r.Text(y, y_at);
                              });
                      });
                    });
            });
          }
          if (key == "inputs") {
            r.List(v, at, [&](const YAML::Node& n, const std::string& i_at) {
              DefinitionInput& in = d.inputs.emplace_back();
              r.Map(n, i_at, {"name", "kind", "offset", "track"},
                    [&](const std::string& k, const YAML::Node& x, const std::string& x_at) {
                      if (k == "name") in.name = r.Text(x, x_at);
                      if (k == "kind") in.kind = r.Text(x, x_at);
                      if (k == "offset") in.offset = r.Text(x, x_at);
                      if (k == "track") in.track = r.Text(x, x_at);
                    });
            });
          }
          if (key == "connections") {
            r.List(v, at, [&](const YAML::Node& n, const std::string& c_at) {
              DefinitionConnection& c = d.connections.emplace_back();
              r.Map(n, c_at, {"name", "description", "from", "to", "direction", "elements"},
                    [&](const std::string& k, const YAML::Node& x, const std::string& x_at) {
                      if (k == "name") c.name = r.Text(x, x_at);
                      if (k == "description") c.description = r.Text(x, x_at);
                      if (k == "from") c.from = r.Text(x, x_at);
                      if (k == "to") c.to = r.Text(x, x_at);
                      if (k == "direction") c.direction = r.Text(x, x_at);
                      if (k != "elements") return;
                      r.List(x, x_at, [&](const YAML::Node& en, const std::string& e_at) {
                        DefinitionElement& e = c.elements.emplace_back();
                        r.Map(en, e_at, {"type", "name", "parameters"},
                              [&](const std::string& ek, const YAML::Node& y,
                                  const std::string& y_at) {
                                if (ek == "type") e.type = r.Text(y, y_at);
                                if (ek == "name") e.name = r.Text(y, y_at);
                                if (ek != "parameters" || y.IsNull()) return;
                                if (!y.IsMap()) {
                                  r.Map(y, y_at, {}, nullptr);  // names the error
                                  return;
                                }
                                for (const auto& role : y) {
                                  const std::string name = role.first.as<std::string>();
                                  e.parameters[name] = r.Text(role.second, y_at + "." + name);
                                }
                              });
                      });
                    });
            });
          }
          if (key == "outputs") {
            r.List(v, at, [&](const YAML::Node& n, const std::string& o_at) {
              d.outputs.push_back(ReadOutput(r, n, o_at));
            });
          }
        });
  return d;
}

}  // namespace

absl::StatusOr<ModelDefinition> ParseDefinitionYaml(const std::string& text,
                                                    const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return absl::InvalidArgumentError(
        absl::StrCat(source, ":", e.mark.line + 1, ":", e.mark.column + 1, ": ", e.msg));
  }
  Reader reader(source);
  ModelDefinition d;
  try {
    d = Read(reader, root);
  } catch (const YAML::Exception& e) {  // a key that is not a scalar, for one
    return absl::InvalidArgumentError(
        absl::StrCat(source, ":", e.mark.line + 1, ":", e.mark.column + 1, ": ", e.msg));
  }
  if (!reader.status().ok()) return reader.status();
  return d;
}

}  // namespace sprung::sim
