#include "cwStroke.h"

#include "cwAtomicFile.h"
#include "cwFormatReaders.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace cw
{
namespace
{

[[noreturn]] void Fail(const std::string& source, const std::string& problem)
{
  throw InputError(source, "", "stroke: " + problem);
}

bool FiniteNumber(const nlohmann::json& v)
{
  return v.is_number() && std::isfinite(v.get<double>());
}

} // namespace

Stroke ParseStroke(const std::string& text, const std::string& source)
{
  nlohmann::json j;
  try
  {
    j = nlohmann::json::parse(text);
  }
  catch (const nlohmann::json::exception& e)
  {
    Fail(source, std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object())
  {
    Fail(source, "expected a JSON object");
  }
  Stroke s;

  if (!j.contains("camera"))
  {
    Fail(source, "missing field \"camera\"");
  }
  if (!j["camera"].is_object())
  {
    Fail(source, "\"camera\" must be an object (the camera file format)");
  }
  // The camera parser names its own field ("camera: missing field \"position\"").
  s.Camera = ParseCamera(j["camera"].dump(), source);

  if (!j.contains("size"))
  {
    Fail(source, "missing field \"size\"");
  }
  const auto& size = j["size"];
  if (!size.is_array() || size.size() != 2 || !size[0].is_number_integer() ||
    !size[1].is_number_integer())
  {
    Fail(source, "\"size\" must be [width, height] in whole pixels");
  }
  const long long w = size[0].get<long long>(), h = size[1].get<long long>();
  if (w <= 0 || h <= 0 || w > 16384 || h > 16384)
  {
    Fail(source, "\"size\" must be between 1 and 16384 pixels in each direction");
  }
  s.Width = static_cast<int>(w);
  s.Height = static_cast<int>(h);

  if (!j.contains("points"))
  {
    Fail(source, "missing field \"points\"");
  }
  const auto& pts = j["points"];
  if (!pts.is_array() || pts.empty())
  {
    Fail(source, "\"points\" must be a non-empty array of [x, y] pixel positions");
  }
  for (size_t i = 0; i < pts.size(); ++i)
  {
    const auto& p = pts[i];
    if (!p.is_array() || p.size() != 2 || !FiniteNumber(p[0]) || !FiniteNumber(p[1]))
    {
      Fail(source, "\"points\"[" + std::to_string(i) + "] must be [x, y] (finite numbers)");
    }
    s.Points.push_back({ { p[0].get<double>(), p[1].get<double>() } });
  }

  if (!j.contains("radius"))
  {
    Fail(source, "missing field \"radius\"");
  }
  if (!FiniteNumber(j["radius"]) || !(j["radius"].get<double>() > 0.0))
  {
    Fail(source, "\"radius\" must be a positive number of pixels");
  }
  s.Radius = j["radius"].get<double>();
  return s;
}

Stroke ReadStroke(const std::string& path)
{
  return ParseStroke(ReadFileBytes(path, size_t(64) << 20), path);
}

std::string StrokeToJson(const Stroke& s)
{
  nlohmann::json j;
  j["camera"] = nlohmann::json::parse(CameraToJson(s.Camera));
  j["size"] = { s.Width, s.Height };
  j["points"] = s.Points;
  j["radius"] = s.Radius;
  return j.dump(2) + "\n";
}

void WriteStroke(const Stroke& stroke, const std::string& path)
{
  AtomicWriteBytes(path, StrokeToJson(stroke));
}

} // namespace cw
