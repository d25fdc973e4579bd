#include "cwCamera.h"

#include "cwAtomicFile.h"
#include "cwFormatReaders.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace cw
{
namespace
{

std::array<double, 3> Vec3(const nlohmann::json& j, const char* key, const std::string& source)
{
  if (!j.contains(key))
  {
    throw InputError(source, "", std::string("camera: missing field \"") + key + "\"");
  }
  const auto& v = j[key];
  if (!v.is_array() || v.size() != 3)
  {
    throw InputError(
      source, "", std::string("camera: \"") + key + "\" must be an array of 3 numbers");
  }
  std::array<double, 3> out{};
  for (size_t i = 0; i < 3; ++i)
  {
    if (!v[i].is_number() || !std::isfinite(v[i].get<double>()))
    {
      throw InputError(source, "", std::string("camera: \"") + key + "\" must hold finite numbers");
    }
    out[i] = v[i].get<double>();
  }
  return out;
}

} // namespace

CameraParameters ParseCamera(const std::string& text, const std::string& source)
{
  nlohmann::json j;
  try
  {
    j = nlohmann::json::parse(text);
  }
  catch (const nlohmann::json::exception& e)
  {
    throw InputError(source, "", std::string("camera: not valid JSON: ") + e.what());
  }
  if (!j.is_object())
  {
    throw InputError(source, "", "camera: expected a JSON object");
  }
  CameraParameters c;
  c.Position = Vec3(j, "position", source);
  c.FocalPoint = Vec3(j, "focal_point", source);
  c.ViewUp = Vec3(j, "view_up", source);
  if (j.contains("view_angle"))
  {
    if (!j["view_angle"].is_number())
    {
      throw InputError(source, "", "camera: \"view_angle\" must be a number (degrees)");
    }
    c.ViewAngle = j["view_angle"].get<double>();
    if (!(c.ViewAngle > 0.0 && c.ViewAngle < 180.0))
    {
      throw InputError(source, "", "camera: \"view_angle\" must be in (0, 180) degrees");
    }
  }
  const double d[3] = { c.Position[0] - c.FocalPoint[0], c.Position[1] - c.FocalPoint[1],
    c.Position[2] - c.FocalPoint[2] };
  if (d[0] == 0 && d[1] == 0 && d[2] == 0)
  {
    throw InputError(source, "", "camera: \"position\" equals \"focal_point\"");
  }
  const double up =
    c.ViewUp[0] * c.ViewUp[0] + c.ViewUp[1] * c.ViewUp[1] + c.ViewUp[2] * c.ViewUp[2];
  if (up == 0)
  {
    throw InputError(source, "", "camera: \"view_up\" is the zero vector");
  }
  return c;
}

CameraParameters ReadCamera(const std::string& path)
{
  return ParseCamera(ReadFileBytes(path, size_t(1) << 20), path);
}

std::string CameraToJson(const CameraParameters& c)
{
  nlohmann::json j;
  j["position"] = c.Position;
  j["focal_point"] = c.FocalPoint;
  j["view_up"] = c.ViewUp;
  j["view_angle"] = c.ViewAngle;
  return j.dump(2) + "\n";
}

void WriteCamera(const CameraParameters& camera, const std::string& path)
{
  AtomicWriteBytes(path, CameraToJson(camera));
}

} // namespace cw
