// The scene parser's materials: <bsdf> elements -> Bsdf (Mitsuba 3's parameters and
// defaults), and <ref> to a named one.
#include "parser_bsdf.h"

#include "parser_texture.h"

#include <cctype>
#include <map>

namespace nusselt::render {
namespace {

struct Conductor {
  const char* name;
  Rgb eta, k;
};
// Complex refractive indices at about 650, 550, 450 nm.
const Conductor kConductors[] = {
    {"none", {0, 0, 0}, {1, 1, 1}},
    {"Au", {0.143, 0.374, 1.442}, {3.983, 2.385, 1.603}},
    {"Ag", {0.155, 0.117, 0.138}, {4.828, 3.122, 2.147}},
    {"Cu", {0.200, 0.924, 1.102}, {3.912, 2.452, 2.142}},
    {"Al", {1.657, 0.880, 0.521}, {9.224, 6.270, 4.837}},
    {"Cr", {3.100, 3.200, 2.300}, {3.300, 3.300, 3.100}},
};

double ior_value(const xml::Ctx& ctx, xml::Props& p, const char* name, double dflt) {
  const pugi::xml_node n = p.find(name);
  if (!n) return dflt;
  const std::string v = ctx.attr(n, "value");
  if (std::string(n.name()) == "string") {
    // Mitsuba 3's table (Hecht, Optics; 0-20 C, ~589 nm), and three names of our own
    static const std::map<std::string, double> kIor = {
        {"vacuum", 1.0},      {"helium", 1.000036},        {"hydrogen", 1.000132},
        {"air", 1.000277},    {"carbon dioxide", 1.00045}, {"water", 1.3330},
        {"acetone", 1.36},    {"ethanol", 1.361},          {"carbon tetrachloride", 1.461},
        {"glycerol", 1.4729}, {"benzene", 1.501},          {"silicone oil", 1.52045},
        {"bromine", 1.661},   {"water ice", 1.31},         {"fused quartz", 1.458},
        {"pyrex", 1.470},     {"acrylic glass", 1.49},     {"polypropylene", 1.49},
        {"bk7", 1.5046},      {"sodium chloride", 1.544},  {"amber", 1.55},
        {"pet", 1.5750},      {"diamond", 2.419},          {"pmma", 1.49},
        {"glass", 1.5},       {"polycarbonate", 1.58}};
    std::string lower = v;
    for (char& ch : lower) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    const auto it = kIor.find(lower);
    if (it == kIor.end()) ctx.fail(n, "unknown index of refraction '" + v + "'");
    return it->second;
  }
  const double x = ctx.number(n, v);
  if (!(x > 0)) ctx.fail(n, std::string("'") + name + "' must be positive");
  return x;
}

// A parameter that may be a texture: its constant value, or (*slot the texture) the
// texture's mean, which Mitsuba's derived weights use.
struct Textured {
  xml::Ctx& ctx;
  xml::Props& p;
  pugi::xml_node n;
  Bsdf& b;
  std::vector<std::string> asked;
  Rgb operator()(const char* name, Rgb dflt, int* slot) {
    asked.push_back(name);
    Rgb v;
    *slot = texture_param(ctx, p, n, name, dflt, &v);
    if (*slot < 0) return v;
    b.textured = true;
    return ctx.scene->textures[size_t(*slot)].mean();
  }
};

int add_bsdf(xml::Ctx& ctx, pugi::xml_node n, const Bsdf& b) {
  ctx.scene->bsdfs.push_back(b);
  const int idx = int(ctx.scene->bsdfs.size()) - 1;
  register_id(ctx, n, &ctx.bsdf_ids, idx);
  return idx;
}

// <bsdf type="mask">: `opacity` (0.5, a texture allowed) over one nested BSDF.
int parse_mask(xml::Ctx& ctx, pugi::xml_node n, xml::Props& p) {
  xml::check_children(ctx, n, {"bsdf", "texture", "ref"});
  pugi::xml_node inner;
  int count = 0;
  for (pugi::xml_node c : n.children("bsdf")) inner = c, ++count;
  if (count != 1) ctx.fail(n, "<bsdf type=\"mask\"> needs exactly one nested <bsdf>");
  Bsdf b = ctx.scene->bsdfs[size_t(parse_bsdf(ctx, inner))];
  if (b.masked) ctx.fail(inner, "a mask inside a mask is not supported");
  Textured tex{ctx, p, n, b, {}};
  b.opacity = tex("opacity", Rgb(0.5), &b.textures.opacity).x;
  if (!(b.opacity >= 0 && b.opacity <= 1)) ctx.fail(n, "'opacity' must be in [0, 1]");
  check_texture_params(ctx, n, tex.asked);
  p.finish();
  b.inner_twosided = b.twosided;
  b.masked = b.twosided = b.special = b.transmitter = true;
  return add_bsdf(ctx, n, b);
}

} // namespace

int parse_bsdf(xml::Ctx& ctx, pugi::xml_node n) {
  const std::string type = ctx.attr(n, "type");
  xml::Props p(ctx, n);
  Bsdf b;
  if (type == "twosided") {
    xml::check_children(ctx, n, {"bsdf"});
    pugi::xml_node inner;
    int count = 0;
    for (pugi::xml_node c : n.children("bsdf")) inner = c, ++count;
    if (count != 1) ctx.fail(n, "<bsdf type=\"twosided\"> needs exactly one nested <bsdf>");
    const int i = parse_bsdf(ctx, inner);
    b = ctx.scene->bsdfs[size_t(i)];
    if (b.masked) { // twosided(mask(x)) is mask(twosided(x))
      if (b.kind >= Bsdf::Kind::dielectric)
        ctx.fail(inner, "<bsdf type=\"twosided\"> cannot wrap a transmissive BSDF");
      b.inner_twosided = true;
    } else if (b.transmits()) { // as Mitsuba: a two-sided transmitter is meaningless
      ctx.fail(inner, "<bsdf type=\"twosided\"> cannot wrap a transmissive BSDF");
    }
    b.twosided = true;
    p.finish();
    return add_bsdf(ctx, n, b);
  }
  if (type == "mask") return parse_mask(ctx, n, p);
  xml::check_children(ctx, n, {"texture", "ref"});
  Textured tex{ctx, p, n, b, {}};
  BsdfTextures& slots = b.textures;
  if (type == "diffuse") {
    b.kind = Bsdf::Kind::diffuse;
    b.reflectance = tex("reflectance", Rgb(0.5), &slots.reflectance);
  } else if (type == "conductor" || type == "roughconductor") {
    b.kind = type == "conductor" ? Bsdf::Kind::conductor : Bsdf::Kind::roughconductor;
    const pugi::xml_node mn = p.find("material");
    std::string mat = mn ? ctx.attr(mn, "value") : "none";
    bool found = false;
    for (const Conductor& c : kConductors)
      if (mat == c.name) b.eta = c.eta, b.k = c.k, found = true;
    if (!found) {
      std::string names;
      for (const Conductor& c : kConductors)
        names += std::string(names.empty() ? "" : ", ") + c.name;
      ctx.fail(mn, "unknown conductor material '" + mat + "' (supported: " + names + ")");
    }
    b.eta = p.get_rgb("eta", b.eta);
    b.k = p.get_rgb("k", b.k);
    b.specular_reflectance = tex("specular_reflectance", Rgb(1), &slots.specular_reflectance);
  } else if (type == "plastic" || type == "roughplastic") {
    b.kind = type == "plastic" ? Bsdf::Kind::plastic : Bsdf::Kind::roughplastic;
    b.diffuse_reflectance = tex("diffuse_reflectance", Rgb(0.5), &slots.diffuse_reflectance);
    b.specular_reflectance = tex("specular_reflectance", Rgb(1), &slots.specular_reflectance);
    b.ior = ior_value(ctx, p, "int_ior", 1.49) / ior_value(ctx, p, "ext_ior", 1.000277);
    b.nonlinear = p.get_bool("nonlinear", false);
  } else if (type == "dielectric" || type == "thindielectric" || type == "roughdielectric") {
    b.kind = type == "dielectric"       ? Bsdf::Kind::dielectric
             : type == "thindielectric" ? Bsdf::Kind::thindielectric
                                        : Bsdf::Kind::roughdielectric;
    b.ior = ior_value(ctx, p, "int_ior", 1.5046) / ior_value(ctx, p, "ext_ior", 1.000277);
    b.specular_reflectance = tex("specular_reflectance", Rgb(1), &slots.specular_reflectance);
    b.specular_transmittance = tex("specular_transmittance", Rgb(1), &slots.specular_transmittance);
    b.sample_visible = p.get_bool("sample_visible", true);
  } else if (type == "null") {
    b.kind = Bsdf::Kind::null;
  } else {
    ctx.fail(n, "unknown BSDF plugin \"" + type +
                    "\" (supported: diffuse, conductor, roughconductor, plastic, roughplastic, "
                    "dielectric, thindielectric, roughdielectric, twosided, mask, null)");
  }
  if (b.kind == Bsdf::Kind::roughconductor || b.kind == Bsdf::Kind::roughplastic ||
      b.kind == Bsdf::Kind::roughdielectric) {
    const pugi::xml_node dn = p.find("distribution");
    const std::string d = dn ? ctx.attr(dn, "value") : "beckmann";
    if (d != "ggx" && d != "beckmann") ctx.fail(dn, "unknown microfacet distribution '" + d + "'");
    b.ggx = d == "ggx";
    if (b.kind == Bsdf::Kind::roughplastic) // Mitsuba: a float there (its tables need one)
      b.alpha = p.get_float("alpha", 0.1);
    else
      b.alpha = tex("alpha", Rgb(0.1), &slots.alpha).x;
    if (p.has("alpha_u") || p.has("alpha_v")) {
      const double au = p.get_float("alpha_u", b.alpha), av = p.get_float("alpha_v", b.alpha);
      if (au != av) ctx.warn(n, "anisotropic roughness is not supported; using the mean");
      b.alpha = 0.5 * (au + av);
    }
    if (!(b.alpha > 0)) ctx.fail(n, "'alpha' must be positive");
  }
  check_texture_params(ctx, n, tex.asked);
  p.finish();
  b.finalize();
  return add_bsdf(ctx, n, b);
}

int ref_bsdf(xml::Ctx& ctx, pugi::xml_node r) {
  const std::string id = ctx.attr(r, "id");
  const auto it = ctx.bsdf_ids.find(id);
  if (it == ctx.bsdf_ids.end()) ctx.fail(r, "reference to unknown id '" + id + "'");
  return it->second;
}

} // namespace nusselt::render
