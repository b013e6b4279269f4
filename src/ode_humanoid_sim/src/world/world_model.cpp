// SDF world -> WorldModel with libsdformat 12: scene boxes, static collision boxes and the
// miniature city's <ril:...> metadata.
#include "ode_humanoid_sim/world_model.h"

#include <sdf/Console.hh>
#include <sdf/sdf.hh>

#include <cmath>
#include <filesystem>
#include <mutex>
#include <regex>
#include <sstream>

#include "ode_humanoid_sim/physics.h"

namespace ode_humanoid_sim {
namespace fs = std::filesystem;

const char* featureClassName(FeatureClass c) {
  switch (c) {
    case FeatureClass::kShape: return "Shape";
    case FeatureClass::kColor: return "Color";
    case FeatureClass::kSymbol: return "Symbol";
    case FeatureClass::kTexture: return "Texture";
  }
  return "?";
}

Eigen::AlignedBox3d WorldBox::bounds() const {
  Eigen::AlignedBox3d b;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d corner((k & 1 ? 0.5 : -0.5) * size.x(), (k & 2 ? 0.5 : -0.5) * size.y(),
                                 (k & 4 ? 0.5 : -0.5) * size.z());
    b.extend(pose * corner);
  }
  return b;
}

const Landmark* WorldModel::landmark(const std::string& name) const {
  for (const Landmark& l : landmarks_)
    if (l.name == name) return &l;
  return nullptr;
}

const Obstacle* WorldModel::obstacle(const std::string& name) const {
  for (const Obstacle& o : obstacles_)
    if (o.name == name) return &o;
  return nullptr;
}

void WorldModel::addTo(PhysicsWorld& physics) const {
  for (const WorldBox& b : static_boxes_) physics.addStaticBox(b.pose, b.size);
}

namespace {

// libsdformat reports some faults (XML syntax, with the line) only on its console: capture
// it while loading. The console is process-wide, hence the lock.
class ConsoleCapture {
 public:
  ConsoleCapture() : lock_(mutex()), stream_(sdf::Console::Instance()->GetMsgStream()) {
    old_ = stream_.GetStream();
    stream_.SetStream(&text_);
  }
  ~ConsoleCapture() { stream_.SetStream(old_); }
  // The captured messages without colours and source locations, one per line.
  std::vector<std::string> lines() const {
    static const std::regex ansi("\x1b\\[[0-9;]*m");
    static const std::regex prefix("^\\s*(Error|Warning|Msg|Dbg)\\s*\\[[^\\]]*\\]\\s*");
    std::vector<std::string> out;
    std::istringstream in(std::regex_replace(text_.str(), ansi, ""));
    for (std::string line; std::getline(in, line);) {
      line = std::regex_replace(line, prefix, "");
      if (line.find_first_not_of(" \t") != std::string::npos) out.push_back(line);
    }
    return out;
  }
  void forward() const {
    if (old_ != nullptr) *old_ << text_.str();
  }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  sdf::Console::ConsoleStream& stream_;
  std::ostream* old_ = nullptr;
  std::ostringstream text_;
};

Eigen::Isometry3d toEigen(const ignition::math::Pose3d& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(p.Rot().W(), p.Rot().X(), p.Rot().Y(), p.Rot().Z())
                   .normalized()
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.Pos().X(), p.Pos().Y(), p.Pos().Z());
  return t;
}

std::string lineOf(const sdf::ElementPtr& e) {
  if (e && e->LineNumber()) return "line " + std::to_string(*e->LineNumber()) + ": ";
  return "";
}

const char* geometryName(sdf::GeometryType t) {
  switch (t) {
    case sdf::GeometryType::EMPTY: return "empty";
    case sdf::GeometryType::BOX: return "box";
    case sdf::GeometryType::CYLINDER: return "cylinder";
    case sdf::GeometryType::PLANE: return "plane";
    case sdf::GeometryType::SPHERE: return "sphere";
    case sdf::GeometryType::MESH: return "mesh";
    case sdf::GeometryType::HEIGHTMAP: return "heightmap";
    case sdf::GeometryType::CAPSULE: return "capsule";
    case sdf::GeometryType::ELLIPSOID: return "ellipsoid";
    default: return "unknown";
  }
}

// Attribute access on <ril:...> elements, whose faults name the element.
class RilElement {
 public:
  RilElement(sdf::ElementPtr e, std::string where, const std::string& source)
      : e_(std::move(e)), where_(std::move(where)), source_(source) {}

  bool has(const std::string& key) const {
    sdf::ParamPtr p = e_->GetAttribute(key);
    return p && !p->GetAsString().empty();
  }
  std::string get(const std::string& key) const {
    if (!has(key)) fail("missing attribute '" + key + "'");
    return e_->GetAttribute(key)->GetAsString();
  }
  [[noreturn]] void fail(const std::string& what) const { throw WorldError(source_, where_ + what); }

  double positive(const std::string& key) const {
    const std::string v = get(key);
    try {
      size_t used = 0;
      const double d = std::stod(v, &used);
      if (used == v.size() && d > 0 && std::isfinite(d)) return d;
    } catch (const std::exception&) {
    }
    fail("attribute " + key + "='" + v + "' is not a positive number (m)");
  }
  bool boolean(const std::string& key) const {
    const std::string v = get(key);
    if (v == "true" || v == "1") return true;
    if (v == "false" || v == "0") return false;
    fail("attribute " + key + "='" + v + "' is not true or false");
  }
  Eigen::Vector2i block() const {
    const std::string v = get("block");
    static const std::regex re("^\\s*(-?\\d+)\\s+(-?\\d+)\\s*$");
    std::smatch m;
    if (!std::regex_match(v, m, re)) fail("attribute block='" + v + "' is not 'bx by'");
    return {std::stoi(m[1]), std::stoi(m[2])};
  }
  static bool parseIntersection(const std::string& s, Eigen::Vector2i* out) {
    static const std::regex re("^\\s*I\\(\\s*(-?\\d+)\\s*,\\s*(-?\\d+)\\s*\\)\\s*$");
    std::smatch m;
    if (!std::regex_match(s, m, re)) return false;
    *out = {std::stoi(m[1]), std::stoi(m[2])};
    return true;
  }
  Eigen::Vector2i intersection(const std::string& key) const {
    const std::string v = get(key);
    Eigen::Vector2i i;
    if (!parseIntersection(v, &i)) fail("attribute " + key + "='" + v + "' is not 'I(i,j)'");
    return i;
  }
  std::array<Eigen::Vector2i, 2> between() const {
    const std::string v = get("between");
    static const std::regex re("^\\s*(I\\([^)]*\\))\\s+(I\\([^)]*\\))\\s*$");
    std::smatch m;
    std::array<Eigen::Vector2i, 2> out;
    if (!std::regex_match(v, m, re) || !parseIntersection(m[1], &out[0]) ||
        !parseIntersection(m[2], &out[1]))
      fail("attribute between='" + v + "' is not 'I(a,b) I(c,d)'");
    return out;
  }
  // "x=i" / "y=j"; "all" only where allowed (returns false then).
  bool street(const std::string& key, bool allow_all, StreetRef* out) const {
    const std::string v = get(key);
    if (allow_all && v == "all") return false;
    static const std::regex re("^\\s*([xy])\\s*=\\s*(-?\\d+)\\s*$");
    std::smatch m;
    if (!std::regex_match(v, m, re))
      fail("attribute " + key + "='" + v + "' is not a street 'x=i' or 'y=j'" +
           (allow_all ? " or 'all'" : ""));
    out->axis = m.str(1)[0];
    out->index = std::stoi(m[2]);
    return true;
  }
  // The two intersections lie on the street and are neighbours.
  void checkOnStreet(const StreetRef& s, const std::array<Eigen::Vector2i, 2>& b) const {
    const int on = s.axis == 'x' ? 0 : 1;
    if (b[0][on] != s.index || b[1][on] != s.index || std::abs(b[0][1 - on] - b[1][1 - on]) != 1)
      fail("between='" + get("between") + "' is not a segment of street " + s.axis + "=" +
           std::to_string(s.index) + " between neighbouring intersections");
  }
  const std::string& where() const { return where_; }

 private:
  sdf::ElementPtr e_;
  std::string where_;
  const std::string& source_;
};

}  // namespace

WorldModel WorldModel::fromSdfFile(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw WorldError(path, "no such file");
  return load(path, true, path, fs::path(path).parent_path().string());
}

WorldModel WorldModel::fromSdfString(const std::string& xml, const std::string& source,
                                     const std::string& base_dir) {
  return load(xml, false, source, base_dir);
}

// One world file: libsdformat's reading of it, then <ril:city>, the light, and each model's
// boxes, landmarks and obstacles into `out`.
struct WorldModel::Loader {
  const std::string& source;
  const std::string& base_dir;
  bool is_file;
  WorldModel out;

  // The model's visuals by their own name, for a landmark's facade.
  struct NamedVisual {
    std::string local_name;
    size_t scene_index;
    Eigen::Vector3d size;
  };

  // libsdformat's errors, with the XML line each names, as one WorldError.
  static sdf::Root parse(const std::string& xml_or_path, bool is_file, const std::string& source) {
    sdf::Root root;
    ConsoleCapture console;
    const sdf::Errors errors = is_file ? root.Load(xml_or_path) : root.LoadSdfString(xml_or_path);
    if (errors.empty()) {
      console.forward();
      return root;
    }
    std::string reason = "libsdformat cannot load it:";
    static const std::regex xml_line("Line number=(\\d+)");
    for (const std::string& line : console.lines()) {
      std::smatch m;
      if (std::regex_search(line, m, xml_line)) reason += " [malformed XML at line " + m.str(1) + "]";
      reason += " " + line + ";";
    }
    size_t shown = 0;
    for (const sdf::Error& e : errors) {
      if (++shown > 4) break;
      reason += " ";
      if (e.LineNumber()) reason += "line " + std::to_string(*e.LineNumber()) + ": ";
      reason += e.Message();
      if (e.XmlPath()) reason += " (" + *e.XmlPath() + ")";
      reason += ";";
    }
    reason.pop_back();
    throw WorldError(source, reason);
  }

  void readCity(const sdf::ElementPtr& wel, const std::string& wwhere) {
    sdf::ElementPtr city = wel->FindElement("ril:city");
    if (!city) throw WorldError(source, wwhere + "missing <ril:city pitch=.. street_width=..> element");
    RilElement c(city, wwhere + "<ril:city>: ", source);
    out.pitch_ = c.positive("pitch");
    out.street_width_ = c.positive("street_width");
    if (out.street_width_ >= out.pitch_)
      c.fail("street_width " + c.get("street_width") + " is not less than pitch " + c.get("pitch"));
  }

  void readLight(const sdf::World& world) {
    if (world.Element()->HasElement("scene")) {
      const ignition::math::Color a = world.Scene()->Ambient(), b = world.Scene()->Background();
      out.scene_.ambient = Eigen::Vector3f(a.R(), a.G(), a.B());
      out.scene_.sky_color = Eigen::Vector3f(b.R(), b.G(), b.B());
    }
    for (uint64_t i = 0; i < world.LightCount(); ++i) {
      const sdf::Light* light = world.LightByIndex(i);
      if (light->Type() != sdf::LightType::DIRECTIONAL) continue;
      const ignition::math::Vector3d d = light->RawPose().Rot() * light->Direction();
      if (d.Length() > 1e-9) out.scene_.sun_direction = Eigen::Vector3d(d.X(), d.Y(), d.Z()).normalized();
      const ignition::math::Color c = light->Diffuse();
      out.scene_.sun_color = Eigen::Vector3f(c.R(), c.G(), c.B());
      break;
    }
  }

  std::string resolveTexture(const std::string& uri, const sdf::Material& material, const std::string& where) const {
    std::string p = uri;
    if (p.rfind("file://", 0) == 0) p = p.substr(7);
    if (p.find("://") != std::string::npos)
      throw WorldError(source, where + "texture '" + uri + "': only file paths are supported");
    fs::path path(p);
    if (path.is_relative()) {
      const fs::path dir =
          !material.FilePath().empty() && is_file ? fs::path(material.FilePath()).parent_path() : fs::path(base_dir);
      path = dir / path;
    }
    // As the file system resolves it: a world reached through a symlink and ".." (a catkin
    // package linked into src/) keeps its textures beside it.
    std::error_code ec;
    const fs::path resolved = fs::weakly_canonical(path, ec);
    if (!ec) path = resolved;
    if (!fs::is_regular_file(path, ec))
      throw WorldError(source, where + "texture '" + uri + "' does not exist (" + path.string() + ")");
    return path.string();
  }

  Eigen::Vector3d boxOf(const sdf::Geometry* g, const std::string& where) const {
    if (g == nullptr || g->Type() != sdf::GeometryType::BOX || g->BoxShape() == nullptr)
      throw WorldError(source, where + "geometry is <" + std::string(g ? geometryName(g->Type()) : "none") +
                                   ">: only <box> is supported");
    const ignition::math::Vector3d s = g->BoxShape()->Size();
    return Eigen::Vector3d(s.X(), s.Y(), s.Z());
  }

  // A pose relative to the model, as a world pose.
  Eigen::Isometry3d poseOf(const sdf::SemanticPose& pose, const Eigen::Isometry3d& model_pose,
                           const std::string& where) const {
    ignition::math::Pose3d p;
    const sdf::Errors perr = pose.Resolve(p, "__model__");
    if (!perr.empty()) throw WorldError(source, where + "pose: " + perr.front().Message());
    return model_pose * toEigen(p);
  }

  // A visual into the scene (its colour, its albedo texture and tile).
  void readVisual(const sdf::Model& model, const sdf::Link& link, const sdf::Visual& v,
                  const Eigen::Isometry3d& model_pose, std::vector<NamedVisual>* visuals) {
    const std::string where = lineOf(v.Element()) + "model '" + model.Name() + "' link '" + link.Name() + "' visual '" +
                              v.Name() + "': ";
    SceneBox box;
    box.name = model.Name() + "/" + link.Name() + "/" + v.Name();
    box.size = boxOf(v.Geom(), where);
    box.pose = poseOf(v.SemanticPose(), model_pose, where);
    if (const sdf::Material* mat = v.Material()) {
      const ignition::math::Color c = mat->Diffuse();
      box.color = Eigen::Vector3f(c.R(), c.G(), c.B());
      if (const sdf::Pbr* pbr = mat->PbrMaterial()) {
        for (sdf::PbrWorkflowType t : {sdf::PbrWorkflowType::METAL, sdf::PbrWorkflowType::SPECULAR}) {
          const sdf::PbrWorkflow* wf = pbr->Workflow(t);
          if (wf != nullptr && !wf->AlbedoMap().empty()) {
            box.texture = resolveTexture(wf->AlbedoMap(), *mat, where);
            break;
          }
        }
      }
    }
    if (sdf::ElementPtr tex = v.Element()->FindElement("ril:texture"))
      box.texture_tile = RilElement(tex, where + "<ril:texture>: ", source).positive("tile");
    visuals->push_back({v.Name(), out.scene_.boxes.size(), box.size});
    out.scene_.boxes.push_back(std::move(box));
  }

  WorldBox readCollision(const sdf::Model& model, const sdf::Link& link, const sdf::Collision& c,
                         const Eigen::Isometry3d& model_pose) const {
    const std::string where = lineOf(c.Element()) + "model '" + model.Name() + "' link '" + link.Name() +
                              "' collision '" + c.Name() + "': ";
    WorldBox box;
    box.name = model.Name() + "/" + link.Name() + "/" + c.Name();
    box.model = model.Name();
    box.size = boxOf(c.Geom(), where);
    box.pose = poseOf(c.SemanticPose(), model_pose, where);
    return box;
  }

  // Where a landmark is (block, intersection, the street it faces and between which
  // intersections), each attribute checked against the others.
  static void readPlace(const RilElement& r, Landmark* l) {
    if (l->definite) {
      for (const char* key : {"block", "faces", "between", "facade"}) r.get(key);  // all present
    } else if (!r.has("block") && !r.has("at")) {
      r.fail("missing attribute 'block' or 'at' (an indefinite landmark is in a block or at an intersection)");
    }
    if (r.has("block")) {
      l->has_block = true;
      l->block = r.block();
    }
    if (r.has("at")) {
      l->has_at = true;
      l->at = r.intersection("at");
    }
    if (!r.has("faces") || !r.street("faces", !l->definite, &l->street)) return;
    l->has_street = true;
    if (l->has_block) {
      const int lo = l->street.axis == 'x' ? l->block.x() : l->block.y();
      if (l->street.index != lo && l->street.index != lo + 1)
        r.fail("faces='" + r.get("faces") + "' is not a street beside block B(" + std::to_string(l->block.x()) + "," +
               std::to_string(l->block.y()) + ")");
    }
    if (r.has("between")) {
      l->between = r.between();
      r.checkOnStreet(l->street, l->between);
    } else if (l->definite) {
      r.get("between");
    }
  }

  // The facade: the visual of the model it names, its outer face.
  void readFacade(const RilElement& r, const std::vector<NamedVisual>& visuals, Landmark* l) const {
    const std::string f = r.get("facade");
    const NamedVisual* found = nullptr;
    for (const NamedVisual& nv : visuals)
      if (nv.local_name == f) {
        if (found) r.fail("facade '" + f + "' names more than one visual");
        found = &nv;
      }
    if (!found) r.fail("facade '" + f + "' is not a visual of the model");
    const SceneBox& fb = out.scene_.boxes[found->scene_index];
    l->has_facade = true;
    l->facade_visual = fb.name;
    l->facade_normal = -fb.pose.linear().col(1);
    l->facade_centre = fb.pose.translation() + l->facade_normal * (fb.size.y() / 2);
    l->facade_size = Eigen::Vector2d(fb.size.x(), fb.size.z());
    l->facade_texture = fb.texture;
  }

  void readLandmark(const sdf::ElementPtr& e, const std::string& model_name, const std::string& mwhere,
                    const std::vector<NamedVisual>& visuals) {
    const sdf::ParamPtr name_attr = e->GetAttribute("name");
    const std::string label =
        name_attr && !name_attr->GetAsString().empty() ? " name='" + name_attr->GetAsString() + "'" : "";
    RilElement r(e, mwhere + "<ril:landmark" + label + ">: ", source);
    Landmark l;
    l.model = model_name;
    l.name = r.get("name");
    const std::string cls = r.get("class");
    if (cls == "Shape") l.feature_class = FeatureClass::kShape;
    else if (cls == "Color") l.feature_class = FeatureClass::kColor;
    else if (cls == "Symbol") l.feature_class = FeatureClass::kSymbol;
    else if (cls == "Texture") l.feature_class = FeatureClass::kTexture;
    else r.fail("unknown class '" + cls + "' (expected Shape, Color, Symbol or Texture)");
    l.definite = r.boolean("definite");
    readPlace(r, &l);
    if (r.has("facade")) readFacade(r, visuals, &l);
    out.landmarks_.push_back(std::move(l));
  }

  void readObstacle(const sdf::ElementPtr& e, const std::string& model_name, const std::string& mwhere,
                    const std::vector<WorldBox>& collisions) {
    RilElement r(e, mwhere + "<ril:obstacle>: ", source);
    Obstacle o;
    o.model = model_name;
    o.name = r.get("name");
    r.street("street", false, &o.street);
    o.between = r.between();
    r.checkOnStreet(o.street, o.between);
    if (collisions.empty()) r.fail("the obstacle model has no collision box");
    o.boxes = collisions;
    for (const WorldBox& b : collisions) o.bounds.extend(b.bounds());
    out.obstacles_.push_back(std::move(o));
  }

  void readModel(const sdf::Model& model) {
    const std::string mwhere = lineOf(model.Element()) + "model '" + model.Name() + "': ";
    if (!model.Static())
      throw WorldError(source, mwhere + "is not static (the simulator has static world geometry only)");
    if (model.ModelCount() > 0) throw WorldError(source, mwhere + "nested models are not supported");
    ignition::math::Pose3d raw;
    const sdf::Errors perr = model.SemanticPose().Resolve(raw);
    if (!perr.empty()) throw WorldError(source, mwhere + "pose: " + perr.front().Message());
    const Eigen::Isometry3d model_pose = toEigen(raw);

    std::vector<WorldBox> collisions;
    std::vector<NamedVisual> visuals;
    for (uint64_t li = 0; li < model.LinkCount(); ++li) {
      const sdf::Link& link = *model.LinkByIndex(li);
      for (uint64_t vi = 0; vi < link.VisualCount(); ++vi)
        readVisual(model, link, *link.VisualByIndex(vi), model_pose, &visuals);
      for (uint64_t ci = 0; ci < link.CollisionCount(); ++ci)
        collisions.push_back(readCollision(model, link, *link.CollisionByIndex(ci), model_pose));
    }
    out.static_boxes_.insert(out.static_boxes_.end(), collisions.begin(), collisions.end());

    const sdf::ElementPtr mel = model.Element();
    for (sdf::ElementPtr e = mel->FindElement("ril:landmark"); e; e = e->GetNextElement("ril:landmark"))
      readLandmark(e, model.Name(), mwhere, visuals);
    for (sdf::ElementPtr e = mel->FindElement("ril:obstacle"); e; e = e->GetNextElement("ril:obstacle"))
      readObstacle(e, model.Name(), mwhere, collisions);
  }
};

WorldModel WorldModel::load(const std::string& xml_or_path, bool is_file, const std::string& source,
                            const std::string& base_dir) {
  const sdf::Root root = Loader::parse(xml_or_path, is_file, source);
  if (root.WorldCount() == 0) throw WorldError(source, "no <world> element");
  const sdf::World* world = root.WorldByIndex(0);
  const std::string wwhere = lineOf(world->Element()) + "world '" + world->Name() + "': ";
  Loader loader{source, base_dir, is_file, WorldModel()};
  loader.out.name_ = world->Name();
  loader.out.source_ = source;
  loader.readCity(world->Element(), wwhere);
  loader.readLight(*world);
  for (uint64_t mi = 0; mi < world->ModelCount(); ++mi) loader.readModel(*world->ModelByIndex(mi));
  return std::move(loader.out);
}

}  // namespace ode_humanoid_sim
