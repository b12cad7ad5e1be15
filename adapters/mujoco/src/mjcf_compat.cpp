#include "mjcf_compat.hpp"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <memory>
#include <set>
#include <string_view>

namespace impctl::mujoco::detail {

namespace {

namespace fs = std::filesystem;

void collect(tinyxml2::XMLElement* e, const char* tag, std::vector<tinyxml2::XMLElement*>& out) {
  for (tinyxml2::XMLElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
    if (std::strcmp(c->Name(), tag) == 0) out.push_back(c);
    collect(c, tag, out);
  }
}

std::string attribute(const tinyxml2::XMLElement* e, const char* name, const std::string& fallback = "") {
  const char* v = e->Attribute(name);
  return v != nullptr ? std::string(v) : fallback;
}

std::string absolute_in(const std::string& folder, const std::string& path) {
  if (path.empty()) return folder;
  const fs::path p(path);
  return p.is_absolute() ? p.string() : (fs::path(folder) / p).lexically_normal().string();
}

// the asset's name: its `name`, or its file's name without folder and extension (MuJoCo's rule)
std::string asset_name(const tinyxml2::XMLElement* asset) {
  if (const char* n = asset->Attribute("name")) return n;
  return fs::path(attribute(asset, "file")).stem().string();
}

bool has_inertial(const tinyxml2::XMLElement* body) { return body->FirstChildElement("inertial") != nullptr; }

std::string body_name(const tinyxml2::XMLElement* body) {
  return std::strcmp(body->Name(), "worldbody") == 0 ? std::string("world") : attribute(body, "name", "(unnamed body)");
}

}  // namespace

mjModel* load_xml_text(const std::string& xml, char* error, int error_size) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "impctl_model.xml";
  mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size()));
  const int file = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[file], xml.data(), xml.size());
  mjModel* m = mj_loadXML(name, vfs.get(), error, error_size);
  mj_deleteVFS(vfs.get());
  return m;
}

bool known_integrator(const char* name) {
  for (const char* k : {"Euler", "RK4", "implicit"}) {
    if (std::strcmp(name, k) == 0) return true;
  }
  return false;
}

MjcfAdaptation adapt_mjcf(tinyxml2::XMLDocument& doc, const std::string& folder, const std::string& field,
                          const std::string& origin, ParamErrors& errors) {
  MjcfAdaptation a;
  tinyxml2::XMLElement* root = doc.RootElement();
  if (root == nullptr) return a;
  // the compiler's folders, made absolute: meshdir and texturedir, each falling back on assetdir
  tinyxml2::XMLElement* compiler = root->FirstChildElement("compiler");
  if (compiler == nullptr) {
    compiler = doc.NewElement("compiler");
    root->InsertFirstChild(compiler);
  }
  const std::string assetdir = attribute(compiler, "assetdir");
  const std::string meshdir = absolute_in(folder, attribute(compiler, "meshdir", assetdir));
  const std::string texturedir = absolute_in(folder, attribute(compiler, "texturedir", assetdir));
  compiler->DeleteAttribute("assetdir");
  compiler->SetAttribute("meshdir", meshdir.c_str());
  compiler->SetAttribute("texturedir", texturedir.c_str());
  const std::string from_geom = attribute(compiler, "inertiafromgeom", "auto");
  std::vector<tinyxml2::XMLElement*> found;
  collect(root, "include", found);
  for (auto* inc : found) {
    if (const char* file = inc->Attribute("file")) inc->SetAttribute("file", absolute_in(folder, file).c_str());
  }
  // an integrator 2.2.2 does not know: impctl needs none from the file
  for (tinyxml2::XMLElement* option = root->FirstChildElement("option"); option != nullptr;
       option = option->NextSiblingElement("option")) {
    const char* integrator = option->Attribute("integrator");
    if (integrator == nullptr || known_integrator(integrator)) continue;
    a.notes.push_back(std::string(origin) + " asks for the integrator '" + integrator +
                      "', which MuJoCo 2.2.2 does not know (it knows Euler, RK4, implicit): impctl reads the model "
                      "without it (a model's terms do not depend on it; the MuJoCo plant steps with semi-implicit "
                      "Euler at simulation.plant_step)");
    option->DeleteAttribute("integrator");
    a.changed = true;
  }
  tinyxml2::XMLElement* world = root->FirstChildElement("worldbody");
  std::vector<tinyxml2::XMLElement*> geoms, materials;
  if (world != nullptr) collect(world, "geom", geoms);
  collect(root, "material", materials);
  std::vector<tinyxml2::XMLElement*> assets;
  for (tinyxml2::XMLElement* section = root->FirstChildElement("asset"); section != nullptr;
       section = section->NextSiblingElement("asset")) {
    for (tinyxml2::XMLElement* e = section->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) assets.push_back(e);
  }
  std::vector<std::string> missing_meshes;
  std::size_t left_out = 0;
  for (tinyxml2::XMLElement* asset : assets) {
    const bool mesh = std::strcmp(asset->Name(), "mesh") == 0;
    const bool texture = std::strcmp(asset->Name(), "texture") == 0;
    const char* file = asset->Attribute("file");
    if ((!mesh && !texture) || file == nullptr) continue;
    const std::string path = absolute_in(mesh ? meshdir : texturedir, file);
    std::error_code ec;
    if (fs::exists(path, ec)) continue;
    const std::string name = asset_name(asset);
    if (texture) {
      for (auto* m : materials) {
        if (attribute(m, "texture") == name) m->DeleteAttribute("texture");
      }
      a.notes.push_back(origin + ": texture file '" + path + "' is missing: left out (it is only looked at)");
      asset->Parent()->DeleteChild(asset);
      a.changed = true;
      continue;
    }
    // the geoms drawn from this mesh: each adds mass to its body unless the body's inertial is
    // explicit (inertiafromgeom "auto") or no geom adds mass ("false")
    std::vector<tinyxml2::XMLElement*> users;
    std::string heavy;
    for (auto* g : geoms) {
      if (attribute(g, "mesh") != name) continue;
      users.push_back(g);
      const auto* body = g->Parent()->ToElement();
      const bool adds_mass = from_geom == "true" || (from_geom == "auto" && !has_inertial(body) &&
                                                     std::strcmp(body->Name(), "worldbody") != 0);
      if (adds_mass && heavy.empty()) heavy = body_name(body);
    }
    if (!heavy.empty()) {
      errors.push_back({field, "'" + origin + "'",
                        "needs the mesh file '" + path + "' (mesh '" + name + "'): body '" + heavy +
                            "' takes its mass and inertia from it. Put the file there, or give the body an explicit "
                            "<inertial>"});
      continue;
    }
    for (auto* g : users) g->Parent()->DeleteChild(g);
    geoms.erase(std::remove_if(geoms.begin(), geoms.end(),
                               [&](tinyxml2::XMLElement* g) { return std::find(users.begin(), users.end(), g) != users.end(); }),
                geoms.end());
    missing_meshes.push_back(path);
    left_out += users.size();
    asset->Parent()->DeleteChild(asset);
    a.changed = true;
  }
  if (!missing_meshes.empty()) {
    std::string files;
    for (std::size_t i = 0; i < missing_meshes.size() && i < 3; ++i) files += (i ? ", " : "") + missing_meshes[i];
    if (missing_meshes.size() > 3) files += ", ...";
    a.notes.push_back(origin + ": " + std::to_string(missing_meshes.size()) + " mesh file(s) are missing (" + files +
                      "): the " + std::to_string(left_out) +
                      " geom(s) drawn from them are left out; they add no mass, since their bodies' inertials are explicit");
  }
  return a;
}

}  // namespace impctl::mujoco::detail
