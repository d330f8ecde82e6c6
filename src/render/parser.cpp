// Mitsuba 3 XML subset -> Scene: the scene level (shapes, BSDFs, emitters, sensor,
// integrator, <default>, <path>, <include>). The property layer is parser_xml.*, the meshes
// parser_mesh.*.
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "parser_bsdf.h"
#include "parser_info.h"
#include "parser_mesh.h"
#include "parser_xml.h"
#include "scene.h"

namespace nusselt::render {
namespace {

constexpr int kMaxIncludeDepth = 15; // as Mitsuba's

Emitter parse_emitter(xml::Ctx& ctx, pugi::xml_node n, int shape) {
  const std::string type = ctx.attr(n, "type");
  xml::check_children(ctx, n, {});
  xml::Props p(ctx, n);
  Emitter e;
  if (type == "area") {
    if (shape < 0) ctx.fail(n, "an <emitter type=\"area\"> must be nested in a <shape>");
    const Shape& s = ctx.scene->shapes[size_t(shape)];
    e.kind = s.kind == Shape::Kind::sphere ? Emitter::Kind::sphere_area : Emitter::Kind::mesh_area;
    e.radiance = p.get_rgb("radiance", Rgb(1));
    e.shape = shape;
  } else if (shape >= 0) {
    ctx.fail(n, "only <emitter type=\"area\"> can be nested in a <shape>");
  } else if (type == "point") {
    e.kind = Emitter::Kind::point;
    e.intensity = p.get_rgb("intensity", Rgb(1));
    const auto tw = p.get_transform("to_world");
    const auto pos = p.get_point("position");
    e.position = pos ? *pos : tw ? tw->point(V3(0)) : V3(0);
  } else if (type == "directional") {
    e.kind = Emitter::Kind::directional;
    e.irradiance = p.get_rgb("irradiance", Rgb(1));
    const auto tw = p.get_transform("to_world");
    const auto dir = p.get_point("direction");
    const V3 d = dir ? *dir : tw ? tw->vector(V3(0, 0, 1)) : V3(0, 0, 1);
    if (!(length(d) > 0)) ctx.fail(n, "directional emitter with a zero direction");
    e.to_light = -normalize(d);
    const pugi::xml_node an = p.find("angle");
    const double angle = an ? ctx.number(an, ctx.attr(an, "value")) : 0;
    if (!(angle >= 0 && angle <= 180)) ctx.fail(an, "'angle' must be in [0, 180] degrees");
    e.half_angle = angle * kPi / 360;
    if (e.half_angle > 0) {
      // Irradiance at normal incidence = L * pi * sin^2(half angle).
      const double s = std::sin(e.half_angle);
      e.radiance = e.irradiance / (kPi * s * s);
    }
  } else if (type == "constant") {
    e.kind = Emitter::Kind::constant;
    e.radiance = p.get_rgb("radiance", Rgb(1));
  } else {
    ctx.fail(n, "unknown emitter plugin \"" + type +
                    "\" (supported: area, point, directional, constant)");
  }
  p.finish();
  if (!finite(e.radiance)) ctx.fail(n, "emitter radiance is not finite");
  if (std::min({e.radiance.x, e.radiance.y, e.radiance.z, e.intensity.x, e.intensity.y,
                e.intensity.z, e.irradiance.x, e.irradiance.y, e.irradiance.z}) < 0)
    ctx.fail(n, "emitter radiance, intensity or irradiance is negative");
  return e;
}

void add_emitter(xml::Ctx& ctx, pugi::xml_node n, const Emitter& e) {
  Scene& sc = *ctx.scene;
  const int idx = int(sc.emitters.size());
  if (e.kind == Emitter::Kind::constant) {
    if (sc.environment >= 0) ctx.fail(n, "more than one constant emitter");
    sc.environment = idx;
  }
  if (e.kind == Emitter::Kind::directional && e.half_angle > 0) sc.suns.push_back(idx);
  if (e.shape >= 0) sc.shapes[size_t(e.shape)].emitter = idx;
  sc.emitters.push_back(e);
}

void parse_shape(xml::Ctx& ctx, pugi::xml_node n) {
  const std::string type = ctx.attr(n, "type");
  xml::check_children(ctx, n, {"bsdf", "ref", "emitter"});
  xml::Props p(ctx, n);
  Shape s;
  s.where = ctx.where(n);
  const Mat4 m = p.get_transform("to_world").value_or(Mat4());
  if (type == "sphere") {
    s.kind = Shape::Kind::sphere;
    const V3 c = p.get_point("center").value_or(V3(0));
    const double r = p.get_float("radius", 1);
    if (!(r > 0)) ctx.fail(n, "sphere radius must be positive");
    s.center = m.point(c);
    const double det = m.det3();
    if (!(std::abs(det) > 0)) ctx.fail(n, "degenerate to_world transform");
    const double sx = length(m.vector({1, 0, 0})), sy = length(m.vector({0, 1, 0})),
                 sz = length(m.vector({0, 0, 1}));
    if (std::abs(sx - sy) > 1e-6 * sx || std::abs(sx - sz) > 1e-6 * sx)
      ctx.warn(n, "non-uniform scale on a sphere; using the mean scale");
    s.radius = r * std::cbrt(std::abs(det));
  } else if (type == "rectangle") {
    add_rectangle(s, m);
  } else if (type == "disk") {
    add_disk(s, m);
  } else if (type == "cube") {
    add_cube(s, m);
  } else if (type == "obj") {
    const pugi::xml_node fn = p.find("filename");
    if (!fn) ctx.fail(n, "<shape type=\"obj\"> needs a 'filename' string");
    const std::string name = ctx.attr(fn, "value");
    const std::string path = ctx.resolve(name);
    if (path.empty())
      ctx.fail(fn, "cannot open OBJ file '" + name + "' (looked for " + ctx.searched(name) + ")");
    add_obj(s, m, path, ctx.where(fn));
  } else {
    ctx.fail(n, "unknown shape plugin \"" + type +
                    "\" (supported: sphere, obj, rectangle, cube, disk)");
  }
  s.flip_normals = p.get_bool("flip_normals", false);
  if (s.flip_normals)
    for (V3& fnrm : s.face_normals) fnrm = -fnrm;
  for (const V3& q : s.positions)
    if (!finite(q)) ctx.fail(n, "shape has non-finite coordinates (check to_world)");

  // BSDF: nested, referenced, or the default diffuse.
  int bsdf = -1, count = 0;
  for (pugi::xml_node c : n.children()) {
    const std::string t = c.name();
    if (t == "bsdf") bsdf = parse_bsdf(ctx, c), ++count;
    if (t == "ref") bsdf = ref_bsdf(ctx, c), ++count;
  }
  if (count > 1) ctx.fail(n, "a shape can have only one BSDF");
  if (count == 0) {
    Bsdf d;
    d.finalize();
    ctx.scene->bsdfs.push_back(d);
    bsdf = int(ctx.scene->bsdfs.size()) - 1;
  }
  s.bsdf = ctx.scene->bsdfs[size_t(bsdf)].kind == Bsdf::Kind::null ? -1 : bsdf;
  p.finish();

  ctx.scene->shapes.push_back(std::move(s));
  const int si = int(ctx.scene->shapes.size()) - 1;
  int emitters = 0;
  for (pugi::xml_node c : n.children("emitter")) {
    if (++emitters > 1) ctx.fail(c, "a shape can carry only one emitter");
    add_emitter(ctx, c, parse_emitter(ctx, c, si));
  }
  Shape& sh = ctx.scene->shapes.back();
  if (sh.emitter >= 0 && sh.kind == Shape::Kind::mesh) compute_area_cdf(sh);
}

void parse_sensor(xml::Ctx& ctx, pugi::xml_node n) {
  Scene& sc = *ctx.scene;
  const std::string type = ctx.attr(n, "type");
  if (type != "perspective")
    ctx.fail(n, "unknown sensor plugin \"" + type + "\" (supported: perspective)");
  xml::check_children(ctx, n, {"film", "sampler"});
  xml::Props p(ctx, n);
  sc.camera_to_world = p.get_transform("to_world").value_or(Mat4());
  sc.fov = p.get_float("fov", 39.3077);
  if (!(sc.fov > 0 && sc.fov < 180)) ctx.fail(n, "'fov' must be in (0, 180) degrees");
  const pugi::xml_node fa = p.find("fov_axis");
  sc.fov_axis = fa ? ctx.attr(fa, "value") : "x";
  if (sc.fov_axis != "x" && sc.fov_axis != "y" && sc.fov_axis != "diagonal" &&
      sc.fov_axis != "smaller" && sc.fov_axis != "larger")
    ctx.fail(fa, "unknown fov_axis '" + sc.fov_axis + "'");
  p.finish();
  for (pugi::xml_node f : n.children("film")) {
    const std::string ft = ctx.attr(f, "type");
    if (ft != "hdrfilm") ctx.fail(f, "unknown film plugin \"" + ft + "\" (supported: hdrfilm)");
    xml::check_children(ctx, f, {"rfilter"});
    xml::Props fp(ctx, f);
    sc.width = fp.get_int("width", 768);
    sc.height = fp.get_int("height", 576);
    if (sc.width < 1 || sc.height < 1 || sc.width > 65536 || sc.height > 65536)
      ctx.fail(f, "film size out of range");
    fp.finish();
    for (pugi::xml_node r : f.children("rfilter")) {
      const std::string rt = ctx.attr(r, "type");
      if (rt == "box")
        sc.filter = FilterKind::box;
      else if (rt == "tent")
        sc.filter = FilterKind::tent;
      else if (rt == "gaussian")
        sc.filter = FilterKind::gaussian;
      else
        ctx.fail(r, "unknown rfilter plugin \"" + rt + "\" (supported: box, tent, gaussian)");
      xml::check_children(ctx, r, {});
      xml::Props rp(ctx, r);
      rp.finish({"radius"});
    }
  }
  for (pugi::xml_node s : n.children("sampler")) {
    const std::string st = ctx.attr(s, "type");
    if (st == "independent")
      sc.sampler = SamplerKind::independent;
    else if (st == "stratified")
      sc.sampler = SamplerKind::stratified;
    else if (st == "multijitter" || st == "ldsampler" || st == "orthogonal")
      sc.sampler = SamplerKind::sobol;
    else
      ctx.fail(s, "unknown sampler plugin \"" + st +
                      "\" (supported: independent, stratified, multijitter, ldsampler)");
    xml::check_children(ctx, s, {});
    xml::Props sp(ctx, s);
    sc.spp = sp.get_int("sample_count", 4);
    if (sc.spp < 1) ctx.fail(s, "'sample_count' must be at least 1");
    sc.sampler_seed = uint64_t(sp.get_int("seed", 0));
    sp.finish();
  }
}

void parse_integrator(xml::Ctx& ctx, pugi::xml_node n) {
  Scene& sc = *ctx.scene;
  const std::string type = ctx.attr(n, "type");
  xml::check_children(ctx, n, {});
  xml::Props p(ctx, n);
  if (type == "direct") {
    const int shading = p.get_int("shading_samples", -1);
    sc.emitter_samples = p.get_int("emitter_samples", shading >= 0 ? shading : 1);
    sc.bsdf_samples = p.get_int("bsdf_samples", shading >= 0 ? shading : 1);
    if (sc.emitter_samples < 0 || sc.bsdf_samples < 0)
      ctx.fail(n, "sample counts must be non-negative");
  } else if (type == "path") {
    sc.max_depth = p.get_int("max_depth", -1);
    sc.rr_depth = p.get_int("rr_depth", 5);
    if (sc.max_depth < -1) ctx.fail(n, "'max_depth' must be -1 or non-negative");
  } else {
    ctx.fail(n, "unknown integrator plugin \"" + type + "\" (supported: direct, path)");
  }
  sc.integrator = type;
  sc.hide_emitters = p.get_bool("hide_emitters", false);
  const pugi::xml_node ls = p.find("light_sampling");
  if (ls) {
    Map l;
    if (!parse_map(ctx.attr(ls, "value").c_str(), &l))
      ctx.fail(ls, "unknown light_sampling '" + ctx.attr(ls, "value") +
                       "' (cone, parallel, radial or hybrid)");
    sc.light_sampling = l;
  }
  const pugi::xml_node lsel = p.find("light_selection");
  if (lsel) {
    LightSelection l;
    if (!parse_light_selection(ctx.attr(lsel, "value"), &l))
      ctx.fail(lsel, "unknown light_selection '" + ctx.attr(lsel, "value") +
                         "' (all, uniform, power or irradiance)");
    sc.light_selection = l;
  }
  p.finish();
}

bool is_dir(const std::string& p) {
  struct stat st;
  return ::stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

std::string dirname_of(const std::string& path) {
  const size_t s = path.find_last_of('/');
  if (s == std::string::npos) return ".";
  if (s == 0) return "/";
  return path.substr(0, s);
}

std::string read_file(const std::string& path, bool* ok) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  if (f) ss << f.rdbuf();
  *ok = f && !f.bad();
  return ss.str();
}

void parse_children(xml::Ctx& ctx, pugi::xml_node root, int depth);

// <include filename="..."/>: resolved like any file of the scene (the <path> folders, then
// the top-level scene's folder, never the including file's); a <scene> root is spliced in
// place, any other root element is parsed as one element of the scene.
void parse_include(xml::Ctx& ctx, pugi::xml_node c, int depth) {
  for (pugi::xml_attribute a : c.attributes())
    if (std::string(a.name()) != "filename")
      ctx.fail(c, "<include> has an unknown attribute '" + std::string(a.name()) + "'");
  const std::string name = ctx.attr(c, "filename");
  if (name.empty()) ctx.fail(c, "<include> needs a 'filename' attribute");
  if (depth >= kMaxIncludeDepth)
    ctx.fail(c, "<include> nested more than " + std::to_string(kMaxIncludeDepth) + " deep");
  const std::string path = ctx.resolve(name);
  if (path.empty() || is_dir(path))
    ctx.fail(c, "included file '" + name + "' not found (looked for " + ctx.searched(name) + ")");
  bool ok = false;
  const std::string text = read_file(path, &ok);
  if (!ok) ctx.fail(c, "cannot read included file '" + path + "'");
  const xml::Source& src = ctx.add_source(text, path, dirname_of(path));
  const pugi::xml_node r = src.doc.document_element();
  if (!r) throw SceneError(path + ":1: no root element");
  if (std::string(r.name()) == "scene")
    parse_children(ctx, r, depth + 1);
  else
    parse_children(ctx, src.doc, depth + 1); // the root element itself
}

// <path value="..."/>: a folder searched first for files named later; relative to the
// current file's folder, else found through the folders already known.
void parse_path(xml::Ctx& ctx, pugi::xml_node c) {
  const std::string v = ctx.attr(c, "value");
  if (v.empty()) ctx.fail(c, "<path> needs a 'value' attribute");
  const xml::Source* src = ctx.source_of(c);
  std::string dir = v;
  if (v[0] != '/') {
    dir = (src ? src->dir : ctx.scene_dir) + "/" + v;
    if (!is_dir(dir)) dir = ctx.resolve(v);
  }
  if (dir.empty() || !is_dir(dir)) ctx.fail(c, "<path>: folder '" + v + "' not found");
  ctx.paths.insert(ctx.paths.begin(), dir);
}

void parse_children(xml::Ctx& ctx, pugi::xml_node root, int depth) {
  for (pugi::xml_node c : root.children()) {
    if (c.type() != pugi::node_element) continue;
    const std::string tag = c.name();
    if (tag == "default") {
      const std::string k = c.attribute("name").value();
      if (k.empty() || !c.attribute("value")) ctx.fail(c, "<default> needs 'name' and 'value'");
      const auto d = ctx.defines.find(k);
      if (d != ctx.defines.end())
        d->second = true; // -D wins
      else
        ctx.vars[k] = ctx.subst(c, c.attribute("value").value());
    } else if (tag == "path") {
      parse_path(ctx, c);
    } else if (tag == "include") {
      parse_include(ctx, c, depth);
    } else if (tag == "bsdf") {
      parse_bsdf(ctx, c);
    } else if (tag == "shape") {
      parse_shape(ctx, c);
    } else if (tag == "emitter") {
      add_emitter(ctx, c, parse_emitter(ctx, c, -1));
    } else if (tag == "sensor") {
      parse_sensor(ctx, c);
    } else if (tag == "integrator") {
      parse_integrator(ctx, c);
    } else {
      ctx.fail(c, "unknown element <" + tag + "> in <scene>");
    }
  }
}

std::shared_ptr<const Scene> parse(const std::string& text, const std::string& name,
                                   const std::map<std::string, std::string>& defines,
                                   const std::string& base_dir) {
  auto scene = std::make_shared<Scene>();
  xml::Ctx ctx;
  ctx.scene = scene.get();
  ctx.scene_dir = base_dir;
  ctx.vars = defines;
  for (const auto& d : defines) ctx.defines[d.first] = false;
  const xml::Source& src = ctx.add_source(text, name, base_dir);
  const pugi::xml_node root = src.doc.child("scene");
  if (!root) throw SceneError(name + ":1: no <scene> root element");
  if (!root.attribute("version")) ctx.warn(root, "<scene> has no version attribute");
  parse_children(ctx, root, 0);
  double sc = 1;
  for (const Shape& s : scene->shapes) {
    if (s.kind == Shape::Kind::sphere)
      sc = std::max(sc, max_comp(vmax(s.center, -s.center)) + s.radius);
    for (const V3& q : s.positions) sc = std::max(sc, max_comp(vmax(q, -q)));
  }
  scene->scene_scale = sc;
  scene->build_accel();
  // A -D the scene never declares nor uses is a typo, not a no-op. (Checked last, so that
  // errors in the scene itself come first and fuzzing still reaches build_accel.)
  for (const auto& d : ctx.defines)
    if (!d.second)
      throw SceneError(name + ": -D " + d.first + "=" + defines.at(d.first) +
                       ": the scene has no parameter '" + d.first + "' (no <default name=\"" +
                       d.first + "\"> and no $" + d.first + ")");
  return scene;
}

} // namespace

std::shared_ptr<const Scene> load_scene_file(const std::string& path,
                                             const std::map<std::string, std::string>& defines) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw SceneError(path + ": cannot open scene file");
  std::stringstream ss;
  ss << f.rdbuf();
  if (f.bad()) throw SceneError(path + ": cannot read scene file");
  return parse(ss.str(), path, defines, dirname_of(path));
}

std::shared_ptr<const Scene> load_scene_string(const std::string& xml, const std::string& name,
                                               const std::map<std::string, std::string>& defines,
                                               const std::string& base_dir) {
  return parse(xml, name, defines, base_dir);
}

const char* filter_name(const Scene& s) {
  switch (s.filter) {
  case FilterKind::box:
    return "box";
  case FilterKind::tent:
    return "tent";
  default:
    return "gaussian";
  }
}

SceneInfo scene_info(const Scene& s) {
  SceneInfo i;
  i.width = s.width, i.height = s.height, i.spp = s.spp, i.sampler = s.sampler;
  i.light_sampling = s.light_sampling;
  i.light_selection = s.light_selection;
  i.integrator = s.integrator;
  i.shapes = s.shapes.size(), i.emitters = s.emitters.size();
  i.warnings = s.warnings;
  return i;
}

} // namespace nusselt::render
