#include "cwRig.h"

#include "cwAtomicFile.h"
#include "cwFormatReaders.h"

#include <nlohmann/json.hpp>

#include <vtkDataObject.h>
#include <vtkFieldData.h>
#include <vtkStringArray.h>

#include <cmath>
#include <set>

namespace cw
{
namespace
{

using json = nlohmann::json;
using ordered_json = nlohmann::ordered_json;

// Frames written with doubles rounded to ~1e-9 still pass; hand-edited ones within 1e-3.
constexpr double UnitTolerance = 1e-3;

/// Checks one JSON value at a time; every error names the full field path.
class Checker
{
public:
  Checker(const std::string& source)
    : Source(source)
  {
  }

  [[noreturn]] void Fail(const std::string& field, const std::string& problem) const
  {
    throw InputError(this->Source, this->Part, "rig: \"" + field + "\" " + problem);
  }

  const json& Get(const json& obj, const std::string& path, const char* key) const
  {
    if (!obj.contains(key))
    {
      this->Fail(Join(path, key), "is missing");
    }
    return obj[key];
  }

  static std::string Join(const std::string& path, const std::string& key)
  {
    return path.empty() ? key : path + "." + key;
  }

  double Number(const json& v, const std::string& field) const
  {
    if (!v.is_number() || !std::isfinite(v.get<double>()))
    {
      this->Fail(field, "must be a finite number");
    }
    return v.get<double>();
  }

  Vec3 Vector(const json& v, const std::string& field) const
  {
    if (!v.is_array() || v.size() != 3)
    {
      this->Fail(field, "must be an array of 3 numbers");
    }
    Vec3 out{};
    for (size_t i = 0; i < 3; ++i)
    {
      out[i] = this->Number(v[i], field + "[" + std::to_string(i) + "]");
    }
    return out;
  }

  Vec3 UnitVector(const json& v, const std::string& field) const
  {
    Vec3 u = this->Vector(v, field);
    if (std::abs(Norm(u) - 1.0) > UnitTolerance)
    {
      this->Fail(field, "must be a unit vector (length " + std::to_string(Norm(u)) + ")");
    }
    return u;
  }

  std::vector<Vec3> VectorList(const json& v, const std::string& field, bool unit) const
  {
    if (!v.is_array())
    {
      this->Fail(field, "must be an array of [x,y,z] arrays");
    }
    std::vector<Vec3> out;
    out.reserve(v.size());
    for (size_t i = 0; i < v.size(); ++i)
    {
      const std::string f = field + "[" + std::to_string(i) + "]";
      out.push_back(unit ? this->UnitVector(v[i], f) : this->Vector(v[i], f));
    }
    return out;
  }

  static double Norm(const Vec3& u) { return std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]); }
  static double Dot(const Vec3& a, const Vec3& b)
  {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  }
  static Vec3 Cross(const Vec3& a, const Vec3& b)
  {
    return { { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] } };
  }

  std::string Source;
  std::string Part;
};

RigBoxFrame ParseFrame(const Checker& c, const json& f, const std::string& path)
{
  if (!f.is_object())
  {
    c.Fail(path, "must be an object");
  }
  RigBoxFrame frame;
  frame.Origin = c.Vector(c.Get(f, path, "origin"), path + ".origin");
  const json& axes = c.Get(f, path, "axes");
  if (!axes.is_array() || axes.size() != 3)
  {
    c.Fail(path + ".axes", "must be an array of 3 unit vectors");
  }
  for (size_t k = 0; k < 3; ++k)
  {
    frame.Axes[k] = c.UnitVector(axes[k], path + ".axes[" + std::to_string(k) + "]");
  }
  for (size_t k = 0; k < 3; ++k)
  {
    const size_t l = (k + 1) % 3;
    if (std::abs(Checker::Dot(frame.Axes[k], frame.Axes[l])) > UnitTolerance)
    {
      c.Fail(path + ".axes",
        "must be orthogonal (axes " + std::to_string(k) + " and " + std::to_string(l) +
          " are not)");
    }
  }
  if (Checker::Dot(Checker::Cross(frame.Axes[0], frame.Axes[1]), frame.Axes[2]) < 0)
  {
    c.Fail(path + ".axes", "must be right-handed (axes[0] x axes[1] = axes[2])");
  }
  frame.ExtentMin = c.Vector(c.Get(f, path, "extent_min"), path + ".extent_min");
  frame.ExtentMax = c.Vector(c.Get(f, path, "extent_max"), path + ".extent_max");
  for (size_t k = 0; k < 3; ++k)
  {
    if (frame.ExtentMin[k] > frame.ExtentMax[k])
    {
      c.Fail(path + ".extent_max[" + std::to_string(k) + "]",
        "must not be less than extent_min[" + std::to_string(k) + "]");
    }
  }
  return frame;
}

RigTubeAxis ParseTubeAxis(const Checker& c, const json& a, const std::string& path)
{
  if (!a.is_object())
  {
    c.Fail(path, "must be an object");
  }
  RigTubeAxis axis;
  axis.Points = c.VectorList(c.Get(a, path, "points"), path + ".points", false);
  if (axis.Points.size() < 2)
  {
    c.Fail(path + ".points", "must hold at least 2 points");
  }
  const size_t n = axis.Points.size();
  const char* keys[3] = { "tangents", "normals", "binormals" };
  std::vector<Vec3>* lists[3] = { &axis.Tangents, &axis.Normals, &axis.Binormals };
  for (int k = 0; k < 3; ++k)
  {
    *lists[k] = c.VectorList(c.Get(a, path, keys[k]), path + "." + keys[k], true);
    if (lists[k]->size() != n)
    {
      c.Fail(path + "." + keys[k], "must hold one vector per point (" + std::to_string(n) + ")");
    }
  }
  if (a.contains("radii"))
  {
    const json& r = a["radii"];
    if (!r.is_array() || r.size() != n)
    {
      c.Fail(
        path + ".radii", "must be an array of one number per point (" + std::to_string(n) + ")");
    }
    for (size_t i = 0; i < n; ++i)
    {
      const std::string f = path + ".radii[" + std::to_string(i) + "]";
      const double v = c.Number(r[i], f);
      if (v < 0)
      {
        c.Fail(f, "must not be negative");
      }
      axis.Radii.push_back(v);
    }
  }
  return axis;
}

RigCylinderAxis ParseCylinderAxis(const Checker& c, const json& a, const std::string& path)
{
  if (!a.is_object())
  {
    c.Fail(path, "must be an object");
  }
  RigCylinderAxis axis;
  axis.Origin = c.Vector(c.Get(a, path, "origin"), path + ".origin");
  axis.Direction = c.UnitVector(c.Get(a, path, "direction"), path + ".direction");
  axis.Radius = c.Number(c.Get(a, path, "radius"), path + ".radius");
  if (!(axis.Radius > 0))
  {
    c.Fail(path + ".radius", "must be positive");
  }
  axis.Length = c.Number(c.Get(a, path, "length"), path + ".length");
  if (!(axis.Length > 0))
  {
    c.Fail(path + ".length", "must be positive");
  }
  return axis;
}

RigWindow ParseWindow(const Checker& c, const json& w, const std::string& path)
{
  if (!w.is_object())
  {
    c.Fail(path, "must be an object");
  }
  RigWindow window;
  for (const Vec3& p : c.VectorList(c.Get(w, path, "points"), path + ".points", false))
  {
    window.Curve.Points.push_back(p);
  }
  const size_t n = window.Curve.Points.size();
  if (w.contains("corners"))
  {
    window.Curve.FourSided = true;
    const json& k = w["corners"];
    if (k.is_string() && k.get<std::string>() == "auto")
    {
      // picked from the curve's best-fit rectangle
    }
    else if (k.is_array() && k.size() == 4)
    {
      for (size_t i = 0; i < 4; ++i)
      {
        if (!k[i].is_number_integer() || k[i].get<long long>() < 0 ||
          k[i].get<long long>() >= static_cast<long long>(n))
        {
          c.Fail(path + ".corners[" + std::to_string(i) + "]",
            "must be an index of points (0.." + std::to_string(static_cast<long long>(n) - 1) +
              ")");
        }
        window.Curve.Corners[i] = static_cast<int>(k[i].get<long long>());
      }
    }
    else
    {
      c.Fail(path + ".corners", "must be four indices into points or \"auto\"");
    }
  }
  const size_t needed = window.Curve.FourSided ? 4 : 3;
  if (n < needed)
  {
    c.Fail(path + ".points",
      "must hold at least " + std::to_string(needed) + " points for a " +
        (window.Curve.FourSided ? "four-sided" : "freeform") + " window (it has " +
        std::to_string(n) + ")");
  }
  if (w.contains("direction"))
  {
    window.Direction = c.Vector(w["direction"], path + ".direction");
  }
  window.Erosion = RigWindow::Planar; // written before "auto": planar
  if (w.contains("erosion"))
  {
    const json& e = w["erosion"];
    if (!e.is_string() || (e != "auto" && e != "surface" && e != "planar"))
    {
      c.Fail(path + ".erosion", "must be \"auto\", \"surface\" or \"planar\"");
    }
    window.Erosion = e == "auto" ? RigWindow::Auto
      : e == "surface"           ? RigWindow::Surface
                                 : RigWindow::Planar;
  }
  if (w.contains("offset"))
  {
    window.Offset = c.Number(w["offset"], path + ".offset");
    if (window.Offset < 0)
    {
      c.Fail(path + ".offset", "must not be negative");
    }
  }
  return window;
}

ordered_json VecJson(const Vec3& v)
{
  return ordered_json::array({ v[0], v[1], v[2] });
}

ordered_json VecListJson(const std::vector<Vec3>& list)
{
  ordered_json out = ordered_json::array();
  for (const auto& v : list)
  {
    out.push_back(VecJson(v));
  }
  return out;
}

ordered_json FrameJson(const RigBoxFrame& f)
{
  ordered_json j;
  j["origin"] = VecJson(f.Origin);
  j["axes"] = ordered_json::array({ VecJson(f.Axes[0]), VecJson(f.Axes[1]), VecJson(f.Axes[2]) });
  j["extent_min"] = VecJson(f.ExtentMin);
  j["extent_max"] = VecJson(f.ExtentMax);
  return j;
}

} // namespace

const char* PartTypeName(PartType type)
{
  switch (type)
  {
    case PartType::Box:
      return "box";
    case PartType::LongTube:
      return "long_tube";
    case PartType::ShortTube:
      return "short_tube";
    case PartType::Shell:
      return "shell";
  }
  return "box";
}

bool ParsePartType(const std::string& text, PartType& type)
{
  for (PartType t : { PartType::Box, PartType::LongTube, PartType::ShortTube, PartType::Shell })
  {
    if (text == PartTypeName(t))
    {
      type = t;
      return true;
    }
  }
  return false;
}

Rig ParseRig(const std::string& text, const std::string& source)
{
  Checker c(source);
  json j;
  try
  {
    j = json::parse(text);
  }
  catch (const json::exception& e)
  {
    throw InputError(source, "", std::string("rig: not valid JSON: ") + e.what());
  }
  if (!j.is_object())
  {
    throw InputError(source, "", "rig: expected a JSON object");
  }
  const json& version = c.Get(j, "", "version");
  if (!version.is_number_integer())
  {
    c.Fail("version", "must be an integer");
  }
  if (version.get<long long>() < 1 || version.get<long long>() > Rig::CurrentVersion)
  {
    c.Fail("version",
      "is " + version.dump() + "; this program reads versions 1 to " +
        std::to_string(Rig::CurrentVersion));
  }
  Rig rig;
  const json& model = c.Get(j, "", "model");
  if (!model.is_string())
  {
    c.Fail("model", "must be a string");
  }
  rig.Model = model.get<std::string>();

  const json& parts = c.Get(j, "", "parts");
  if (!parts.is_array())
  {
    c.Fail("parts", "must be an array");
  }
  std::set<std::string> names;
  for (size_t i = 0; i < parts.size(); ++i)
  {
    const std::string path = "parts[" + std::to_string(i) + "]";
    c.Part.clear();
    const json& p = parts[i];
    if (!p.is_object())
    {
      c.Fail(path, "must be an object");
    }
    RigPart part;
    const json& name = c.Get(p, path, "name");
    if (!name.is_string() || name.get<std::string>().empty())
    {
      c.Fail(path + ".name", "must be a non-empty string");
    }
    part.Name = name.get<std::string>();
    c.Part = part.Name;
    if (!names.insert(part.Name).second)
    {
      c.Fail(path + ".name", "repeats the name of an earlier part");
    }
    const json& type = c.Get(p, path, "type");
    if (!type.is_string() || !ParsePartType(type.get<std::string>(), part.Type))
    {
      c.Fail(path + ".type", "must be one of \"box\", \"long_tube\", \"short_tube\", \"shell\"");
    }
    part.Confidence = c.Number(c.Get(p, path, "confidence"), path + ".confidence");
    if (part.Confidence < 0 || part.Confidence > 1)
    {
      c.Fail(path + ".confidence", "must be in [0, 1]");
    }
    const json& isAuto = c.Get(p, path, "auto");
    if (!isAuto.is_boolean())
    {
      c.Fail(path + ".auto", "must be true or false");
    }
    part.Auto = isAuto.get<bool>();
    switch (part.Type)
    {
      case PartType::Box:
        part.Frame = ParseFrame(c, c.Get(p, path, "frame"), path + ".frame");
        part.HasFrame = true;
        break;
      case PartType::Shell:
        if (p.contains("frame"))
        {
          part.Frame = ParseFrame(c, p["frame"], path + ".frame");
          part.HasFrame = true;
        }
        if (p.contains("window"))
        {
          if (version.get<long long>() < 2)
          {
            c.Fail(path + ".window", "needs a version 2 rig (version 1 has no windows)");
          }
          part.Window = ParseWindow(c, p["window"], path + ".window");
          part.HasWindow = true;
        }
        break;
      case PartType::LongTube:
        part.Tube = ParseTubeAxis(c, c.Get(p, path, "axis"), path + ".axis");
        break;
      case PartType::ShortTube:
        part.Cylinder = ParseCylinderAxis(c, c.Get(p, path, "axis"), path + ".axis");
        break;
    }
    if (part.Type != PartType::Shell && p.contains("window"))
    {
      c.Fail(path + ".window",
        "is a shell's mapping; the part is a " + std::string(PartTypeName(part.Type)));
    }
    rig.Parts.push_back(std::move(part));
  }
  c.Part.clear();

  const json& views = c.Get(j, "", "views");
  if (!views.is_array())
  {
    c.Fail("views", "must be an array");
  }
  for (size_t i = 0; i < views.size(); ++i)
  {
    const std::string path = "views[" + std::to_string(i) + "]";
    const json& v = views[i];
    if (!v.is_object())
    {
      c.Fail(path, "must be an object");
    }
    RigView view;
    const json& name = c.Get(v, path, "name");
    if (!name.is_string())
    {
      c.Fail(path + ".name", "must be a string");
    }
    view.Name = name.get<std::string>();
    const json& camera = c.Get(v, path, "camera");
    try
    {
      view.Camera = ParseCamera(camera.dump(), source);
    }
    catch (const InputError& e)
    {
      c.Fail(path + ".camera", "is not a valid camera: " + e.Problem());
    }
    rig.Views.push_back(view);
  }
  return rig;
}

Rig ReadRig(const std::string& path)
{
  return ParseRig(ReadFileBytes(path, size_t(1) << 30), path);
}

std::string RigToJson(const Rig& rig)
{
  ordered_json j;
  j["version"] = Rig::CurrentVersion;
  j["model"] = rig.Model;
  j["parts"] = ordered_json::array();
  for (const RigPart& p : rig.Parts)
  {
    ordered_json part;
    part["name"] = p.Name;
    part["type"] = PartTypeName(p.Type);
    part["confidence"] = p.Confidence;
    part["auto"] = p.Auto;
    switch (p.Type)
    {
      case PartType::Box:
        part["frame"] = FrameJson(p.Frame);
        break;
      case PartType::Shell:
        if (p.HasFrame)
        {
          part["frame"] = FrameJson(p.Frame);
        }
        if (p.HasWindow)
        {
          ordered_json window;
          window["points"] = VecListJson(p.Window.Curve.Points);
          if (p.Window.Curve.FourSided)
          {
            const auto& k = p.Window.Curve.Corners;
            window["corners"] =
              k[0] < 0 ? ordered_json("auto") : ordered_json::array({ k[0], k[1], k[2], k[3] });
          }
          if (p.Window.Direction != Vec3{ { 0, 0, 0 } })
          {
            window["direction"] = VecJson(p.Window.Direction);
          }
          if (p.Window.Offset > 0)
          {
            window["offset"] = p.Window.Offset;
          }
          window["erosion"] = p.Window.Erosion == RigWindow::Auto ? "auto"
            : p.Window.Erosion == RigWindow::Surface              ? "surface"
                                                                  : "planar";
          part["window"] = window;
        }
        break;
      case PartType::LongTube:
      {
        ordered_json axis;
        axis["points"] = VecListJson(p.Tube.Points);
        axis["tangents"] = VecListJson(p.Tube.Tangents);
        axis["normals"] = VecListJson(p.Tube.Normals);
        axis["binormals"] = VecListJson(p.Tube.Binormals);
        if (!p.Tube.Radii.empty())
        {
          axis["radii"] = p.Tube.Radii;
        }
        part["axis"] = axis;
        break;
      }
      case PartType::ShortTube:
      {
        ordered_json axis;
        axis["origin"] = VecJson(p.Cylinder.Origin);
        axis["direction"] = VecJson(p.Cylinder.Direction);
        axis["radius"] = p.Cylinder.Radius;
        axis["length"] = p.Cylinder.Length;
        part["axis"] = axis;
        break;
      }
    }
    j["parts"].push_back(part);
  }
  j["views"] = ordered_json::array();
  for (const RigView& v : rig.Views)
  {
    ordered_json view;
    view["name"] = v.Name;
    view["camera"] = ordered_json::parse(CameraToJson(v.Camera));
    j["views"].push_back(view);
  }
  return j.dump(1) + "\n";
}

void WriteRig(const Rig& rig, const std::string& path)
{
  AtomicWriteBytes(path, RigToJson(rig));
}

std::optional<Rig> FilterInputRig(vtkDataObject* input, const std::optional<Rig>& given,
  const std::string& json, const std::string& jsonSource)
{
  if (given)
  {
    return given;
  }
  if (!json.empty())
  {
    return ParseRig(json, jsonSource);
  }
  auto* array = input && input->GetFieldData()
    ? vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("CutawayRig"))
    : nullptr;
  if (!array || array->GetNumberOfValues() < 1)
  {
    return std::nullopt;
  }
  return ParseRig(array->GetValue(0), "the input's CutawayRig field data");
}

} // namespace cw
