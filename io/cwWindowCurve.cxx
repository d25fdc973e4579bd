#include "cwWindowCurve.h"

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
  throw InputError(source, "", "window curve: " + problem);
}

} // namespace

WindowCurve ParseWindowCurve(const std::string& text, const std::string& source)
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
  if (!j.contains("points"))
  {
    Fail(source, "missing field \"points\"");
  }
  const auto& points = j["points"];
  if (!points.is_array())
  {
    Fail(source, "\"points\" must be an array of [x, y, z] model points");
  }
  WindowCurve curve;
  for (size_t i = 0; i < points.size(); ++i)
  {
    const auto& p = points[i];
    if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() ||
      !p[2].is_number())
    {
      Fail(source, "points[" + std::to_string(i) + "] must be [x, y, z]");
    }
    std::array<double, 3> q{ { p[0].get<double>(), p[1].get<double>(), p[2].get<double>() } };
    if (!std::isfinite(q[0]) || !std::isfinite(q[1]) || !std::isfinite(q[2]))
    {
      Fail(source, "points[" + std::to_string(i) + "] is not finite");
    }
    curve.Points.push_back(q);
  }
  if (j.contains("corners"))
  {
    curve.FourSided = true;
    const auto& c = j["corners"];
    if (c.is_string() && c.get<std::string>() == "auto")
    {
      // picked from the curve's best-fit rectangle
    }
    else if (c.is_array() && c.size() == 4)
    {
      for (size_t k = 0; k < 4; ++k)
      {
        if (!c[k].is_number_integer() || c[k].get<long long>() < 0 ||
          c[k].get<long long>() >= static_cast<long long>(curve.Points.size()))
        {
          Fail(source,
            "corners[" + std::to_string(k) + "] must be an index of \"points\" (0.." +
              std::to_string(static_cast<long long>(curve.Points.size()) - 1) + ")");
        }
        curve.Corners[k] = static_cast<int>(c[k].get<long long>());
      }
    }
    else
    {
      Fail(source, "\"corners\" must be four indices into \"points\" or \"auto\"");
    }
  }
  const size_t needed = curve.FourSided ? 4 : 3;
  if (curve.Points.size() < needed)
  {
    Fail(source,
      "\"points\" needs at least " + std::to_string(needed) + " points for a " +
        (curve.FourSided ? "four-sided" : "freeform") + " window (it has " +
        std::to_string(curve.Points.size()) + ")");
  }
  return curve;
}

WindowCurve ReadWindowCurve(const std::string& path)
{
  return ParseWindowCurve(ReadFileBytes(path, size_t(64) << 20), path);
}

std::string WindowCurveToJson(const WindowCurve& curve)
{
  nlohmann::json j;
  j["points"] = nlohmann::json::array();
  for (const auto& p : curve.Points)
  {
    j["points"].push_back({ p[0], p[1], p[2] });
  }
  if (curve.FourSided)
  {
    if (curve.Corners[0] < 0)
    {
      j["corners"] = "auto";
    }
    else
    {
      j["corners"] = { curve.Corners[0], curve.Corners[1], curve.Corners[2], curve.Corners[3] };
    }
  }
  return j.dump() + "\n";
}

void WriteWindowCurve(const WindowCurve& curve, const std::string& path)
{
  AtomicWriteBytes(path, WindowCurveToJson(curve));
}

} // namespace cw
