// <texture type="bitmap|checkerboard">, Mitsuba 3's parameters and defaults.
#include "parser_texture.h"

#include <algorithm>

namespace nusselt::render {
namespace {

void set_to_uv(Texture* t, xml::Props& p) {
  const auto m = p.get_transform("to_uv");
  if (!m) return;
  // the 2D affine part: (u, v, 0, 1) through the 4x4
  const double a[6] = {m->m[0][0], m->m[0][1], m->m[0][3], m->m[1][0], m->m[1][1], m->m[1][3]};
  std::copy(a, a + 6, t->to_uv);
}

std::string one_of(const xml::Ctx& ctx, xml::Props& p, const char* name, const std::string& dflt,
                   std::initializer_list<const char*> allowed) {
  const pugi::xml_node n = p.find(name);
  const std::string v = n ? ctx.attr(n, "value") : dflt;
  std::string list;
  for (const char* a : allowed) {
    if (v == a) return v;
    list += std::string(list.empty() ? "" : ", ") + a;
  }
  ctx.fail(n, std::string("unknown ") + name + " '" + v + "' (supported: " + list + ")");
}

} // namespace

int parse_texture(xml::Ctx& ctx, pugi::xml_node n) {
  const std::string type = ctx.attr(n, "type");
  xml::check_children(ctx, n, {});
  xml::Props p(ctx, n);
  Texture t;
  if (type == "bitmap") {
    t.nearest = one_of(ctx, p, "filter_type", "bilinear", {"bilinear", "nearest"}) == "nearest";
    const std::string w = one_of(ctx, p, "wrap_mode", "repeat", {"repeat", "mirror", "clamp"});
    t.wrap = w == "repeat"   ? Texture::Wrap::repeat
             : w == "mirror" ? Texture::Wrap::mirror
                             : Texture::Wrap::clamp;
    load_image_param(ctx, p, n, p.get_bool("raw", false), &t);
  } else if (type == "checkerboard") {
    t.kind = Texture::Kind::checkerboard;
    t.color0 = p.get_rgb("color0", Rgb(0.4));
    t.color1 = p.get_rgb("color1", Rgb(0.2));
  } else {
    ctx.fail(n, "unknown texture plugin \"" + type + "\" (supported: bitmap, checkerboard)");
  }
  set_to_uv(&t, p);
  p.finish({"format", "accel"});
  ctx.scene->textures.push_back(std::move(t));
  const int idx = int(ctx.scene->textures.size()) - 1;
  register_id(ctx, n, &ctx.texture_ids, idx);
  return idx;
}

void register_id(const xml::Ctx& ctx, pugi::xml_node n, std::map<std::string, int>* ids, int idx) {
  const std::string id = ctx.attr(n, "id");
  if (id.empty()) return;
  if (ids->count(id)) ctx.fail(n, "duplicate id '" + id + "'");
  (*ids)[id] = idx;
}

void load_image_param(xml::Ctx& ctx, xml::Props& p, pugi::xml_node plugin, bool raw, Texture* t) {
  const pugi::xml_node fn = p.find("filename");
  if (!fn)
    ctx.fail(plugin, std::string("<") + plugin.name() + " type=\"" + ctx.attr(plugin, "type") +
                         "\"> needs a 'filename' string");
  const std::string name = ctx.attr(fn, "value");
  const std::string path = ctx.resolve(name);
  if (path.empty())
    ctx.fail(fn, "cannot open image '" + name + "' (looked for " + ctx.searched(name) + ")");
  load_bitmap(t, path, raw, ctx.where(fn));
}

int texture_param(xml::Ctx& ctx, xml::Props& p, pugi::xml_node plugin, const std::string& name,
                  Rgb dflt, Rgb* value) {
  *value = dflt;
  for (pugi::xml_node c : plugin.children()) {
    const std::string tag = c.name();
    if ((tag != "texture" && tag != "ref") || ctx.attr(c, "name") != name) continue;
    if (p.has(name)) ctx.fail(c, "parameter '" + name + "' given twice");
    if (tag == "texture") return parse_texture(ctx, c);
    const std::string id = ctx.attr(c, "id");
    const auto it = ctx.texture_ids.find(id);
    if (it == ctx.texture_ids.end()) ctx.fail(c, "reference to unknown texture id '" + id + "'");
    return it->second;
  }
  *value = p.get_rgb(name, dflt);
  return -1;
}

void check_texture_params(const xml::Ctx& ctx, pugi::xml_node plugin,
                          const std::vector<std::string>& asked) {
  for (pugi::xml_node c : plugin.children()) {
    const std::string tag = c.name();
    if (tag != "texture" && tag != "ref") continue;
    const std::string name = ctx.attr(c, "name");
    if (name.empty()) ctx.fail(c, "<" + tag + "> inside <" + plugin.name() + "> needs a 'name'");
    if (std::find(asked.begin(), asked.end(), name) == asked.end())
      ctx.fail(c, "parameter '" + name + "' of <" + plugin.name() + " type=\"" +
                      ctx.attr(plugin, "type") + "\"> cannot be a texture");
  }
}

} // namespace nusselt::render
