// The scene parser's textures (internal): <texture> -> Scene::textures, and the BSDF and
// emitter parameters that may be one.
#pragma once
#include <map>
#include <string>

#include <pugixml.hpp>

#include "parser_xml.h"

namespace nusselt::render {

// Records `n`'s id (if any) for index idx in *ids; a second use of an id is an error.
void register_id(const xml::Ctx& ctx, pugi::xml_node n, std::map<std::string, int>* ids, int idx);
// Reads the image that `plugin`'s 'filename' names (resolved as every file of the scene).
void load_image_param(xml::Ctx& ctx, xml::Props& p, pugi::xml_node plugin, bool raw, Texture* t);

// Parses a <texture> (registering its id) and returns its index in Scene::textures.
int parse_texture(xml::Ctx& ctx, pugi::xml_node n);

// A parameter of `plugin` that may be a texture: a nested <texture name="...">, a
// <ref name="..." id="..."/> to a named one, or a value (*value, dflt when absent). Returns
// the texture's index, or -1 for a value.
int texture_param(xml::Ctx& ctx, xml::Props& p, pugi::xml_node plugin, const std::string& name,
                  Rgb dflt, Rgb* value);
// Fails on a nested <texture> or <ref name=...> whose name is not among those asked for.
void check_texture_params(const xml::Ctx& ctx, pugi::xml_node plugin,
                          const std::vector<std::string>& asked);

} // namespace nusselt::render
