// The XML property layer of the scene parser (internal): the source files of one scene
// (the top-level one and its <include>s) with file:line for every node, $name substitution,
// typed values and transforms, a plugin's value properties, and Mitsuba's file resolver.
#pragma once
#include <initializer_list>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <pugixml.hpp>

#include "scene.h"
#include "spectra/spectrum.h"

namespace nusselt::render::xml {

// One XML file (or string) of the scene.
struct Source {
  std::string file; // as named in messages
  std::string dir;  // its folder (a relative <path> is tried here first)
  pugi::xml_document doc;
  std::vector<size_t> line_starts; // offsets of the lines' first characters
};

struct Ctx {
  std::vector<std::unique_ptr<Source>> sources; // [0] is the top-level scene
  std::string scene_dir;                        // the top-level scene's folder
  std::vector<std::string> paths;               // <path> folders, the latest first
  std::map<std::string, std::string> vars;      // $name values
  // -D names -> declared (<default>) or used ($name) by the scene; filled while parsing
  mutable std::map<std::string, bool> defines;
  Scene* scene = nullptr;
  std::map<std::string, int> bsdf_ids;
  std::map<std::string, pugi::xml_node> shapegroups; // id -> <shape type="shapegroup">
  int sensors = 0;                                   // <sensor> elements seen

  // Parses `text` as a new source; malformed XML is reported at `file`:line.
  Source& add_source(const std::string& text, const std::string& file, const std::string& dir);
  void mark_used(pugi::xml_node n) const; // the -D names that n's subtree mentions as $name
  const Source* source_of(pugi::xml_node n) const;
  std::string where(pugi::xml_node n) const;
  [[noreturn]] void fail(pugi::xml_node n, const std::string& msg) const;
  void warn(pugi::xml_node n, const std::string& msg) const;

  // Attribute value with $name substitution ("" when absent).
  std::string attr(pugi::xml_node n, const char* name) const;
  bool has(pugi::xml_node n, const char* name) const { return bool(n.attribute(name)); }
  std::string subst(pugi::xml_node n, const std::string& s) const;

  double number(pugi::xml_node n, const std::string& s) const;
  std::vector<double> numbers(pugi::xml_node n, const std::string& s) const;
  V3 xyz(pugi::xml_node n, double dflt) const;
  V3 triple(pugi::xml_node n, const char* name) const;
  Mat4 transform(pugi::xml_node t) const;

  // A file named in the scene, as Mitsuba resolves it: the <path> folders (the latest
  // first), then the top-level scene's folder, then the name as it is. Empty if none exists.
  std::string resolve(const std::string& name) const;
  // Where a file that was not found was looked for, for messages.
  std::string searched(const std::string& name) const;
};

bool is_value_tag(const std::string& tag);

// Child plugin elements other than the listed tags are errors.
void check_children(const Ctx& ctx, pugi::xml_node n, std::initializer_list<const char*> allowed);

// The value-type parameters of one plugin element; finish() rejects the unused ones.
class Props {
public:
  Props(const Ctx& ctx, pugi::xml_node plugin);
  pugi::xml_node find(const std::string& name);
  bool has(const std::string& name) const;
  double get_float(const std::string& name, double dflt);
  int get_int(const std::string& name, int dflt);
  bool get_bool(const std::string& name, bool dflt);
  std::string get_string(const std::string& name, const std::string& dflt);
  Rgb get_rgb(const std::string& name, Rgb dflt);
  std::optional<V3> get_point(const std::string& name);
  std::optional<Mat4> get_transform(const std::string& name);
  // Unused parameters: warnings for the harmless ones (things we do not model), else errors.
  void finish(std::initializer_list<const char*> harmless = {});

private:
  struct Item {
    std::string name;
    pugi::xml_node node;
    bool used;
  };
  std::string value(pugi::xml_node n);
  Rgb spectrum(pugi::xml_node n, const std::string& name);
  Rgb blackbody(pugi::xml_node n, spectra::Role role);
  void expect(pugi::xml_node n, std::initializer_list<const char*> tags);
  const Ctx& ctx_;
  pugi::xml_node plugin_;
  std::vector<Item> items_;
};

} // namespace nusselt::render::xml
