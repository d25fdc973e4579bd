#include "cwPipeline.h"

#include "cwFormatReaders.h"

#include "cwAtomicFile.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace cw
{
namespace
{

using json = nlohmann::json;

[[noreturn]] void Fail(const std::string& source, const std::string& field, const std::string& what)
{
  throw InputError(source, "", "pipeline: " + field + ": " + what);
}

std::string String(const json& j, const std::string& field, const std::string& source)
{
  if (!j.is_string())
  {
    Fail(source, field, "must be a string");
  }
  return j.get<std::string>();
}

std::vector<std::string> StringList(
  const json& j, const std::string& field, const std::string& source)
{
  if (!j.is_array())
  {
    Fail(source, field, "must be an array of strings");
  }
  std::vector<std::string> out;
  for (size_t i = 0; i < j.size(); ++i)
  {
    out.push_back(String(j[i], field + "[" + std::to_string(i) + "]", source));
  }
  return out;
}

int Size(const json& j, const std::string& field, const std::string& source)
{
  if (!j.is_number_integer() && !j.is_number_unsigned())
  {
    Fail(source, field, "must be an integer number of pixels");
  }
  const long long v = j.get<long long>();
  if (v < 1 || v > 8192)
  {
    Fail(source, field, "must be in [1, 8192] pixels");
  }
  return static_cast<int>(v);
}

PipelineValue Value(const json& j, const std::string& field, const std::string& source)
{
  if (j.is_boolean())
  {
    return PipelineValue::FromBool(j.get<bool>());
  }
  if (j.is_number())
  {
    const double x = j.get<double>();
    if (!std::isfinite(x))
    {
      Fail(source, field, "must be a finite number");
    }
    return PipelineValue::FromNumber(x);
  }
  if (j.is_string())
  {
    return PipelineValue::FromString(j.get<std::string>());
  }
  if (j.is_array() && j.size() == 3)
  {
    std::array<double, 3> v{};
    for (size_t i = 0; i < 3; ++i)
    {
      if (!j[i].is_number() || !std::isfinite(j[i].get<double>()))
      {
        Fail(source, field + "[" + std::to_string(i) + "]", "must be a finite number");
      }
      v[i] = j[i].get<double>();
    }
    return PipelineValue::FromVector(v);
  }
  Fail(source, field, "must be a boolean, a number, a string or an array of 3 numbers");
}

void CheckKeys(const json& j, const std::vector<std::string>& known, const std::string& field,
  const std::string& source)
{
  for (auto it = j.begin(); it != j.end(); ++it)
  {
    bool ok = false;
    for (const auto& k : known)
    {
      ok = ok || it.key() == k;
    }
    if (!ok)
    {
      Fail(source, (field.empty() ? "" : field + ".") + it.key(), "unknown field");
    }
  }
}

json ValueToJson(const PipelineValue& v)
{
  switch (v.Type)
  {
    case PipelineValue::Kind::Bool:
      return v.Bool;
    case PipelineValue::Kind::String:
      return v.String;
    case PipelineValue::Kind::Vector:
      return json::array({ v.Vector[0], v.Vector[1], v.Vector[2] });
    case PipelineValue::Kind::Number:
    default:
      return v.Number;
  }
}

} // namespace

PipelineValue PipelineValue::FromBool(bool b)
{
  PipelineValue v;
  v.Type = Kind::Bool;
  v.Bool = b;
  return v;
}

PipelineValue PipelineValue::FromNumber(double x)
{
  PipelineValue v;
  v.Type = Kind::Number;
  v.Number = x;
  return v;
}

PipelineValue PipelineValue::FromString(std::string s)
{
  PipelineValue v;
  v.Type = Kind::String;
  v.String = std::move(s);
  return v;
}

PipelineValue PipelineValue::FromVector(const std::array<double, 3>& a)
{
  PipelineValue v;
  v.Type = Kind::Vector;
  v.Vector = a;
  return v;
}

bool PipelineValue::operator==(const PipelineValue& o) const
{
  if (this->Type != o.Type)
  {
    return false;
  }
  switch (this->Type)
  {
    case Kind::Bool:
      return this->Bool == o.Bool;
    case Kind::String:
      return this->String == o.String;
    case Kind::Vector:
      return this->Vector == o.Vector;
    case Kind::Number:
    default:
      return this->Number == o.Number;
  }
}

bool PipelineStep::operator==(const PipelineStep& o) const
{
  return this->Type == o.Type && this->Enabled == o.Enabled && this->Parts == o.Parts &&
    this->Parameters == o.Parameters;
}

Pipeline ParsePipeline(const std::string& text, const std::string& source)
{
  json j;
  try
  {
    j = json::parse(text);
  }
  catch (const json::exception& e)
  {
    throw InputError(source, "", std::string("pipeline: not valid JSON: ") + e.what());
  }
  if (!j.is_object())
  {
    throw InputError(source, "", "pipeline: expected a JSON object");
  }
  CheckKeys(j, { "version", "source", "rig", "steps", "view" }, "", source);
  if (!j.contains("version") || !j["version"].is_number_integer() ||
    j["version"].get<long long>() != Pipeline::CurrentVersion)
  {
    Fail(source, "version", "must be 1");
  }
  Pipeline p;
  if (!j.contains("source") || !j["source"].is_object() || !j["source"].contains("model"))
  {
    Fail(source, "source.model", "missing (the model file or folder the pipeline reads)");
  }
  CheckKeys(j["source"], { "model" }, "source", source);
  p.Model = String(j["source"]["model"], "source.model", source);
  if (p.Model.empty())
  {
    Fail(source, "source.model", "must not be empty");
  }
  if (j.contains("rig"))
  {
    p.Rig = String(j["rig"], "rig", source);
  }
  if (j.contains("steps"))
  {
    const json& steps = j["steps"];
    if (!steps.is_array())
    {
      Fail(source, "steps", "must be an array");
    }
    for (size_t i = 0; i < steps.size(); ++i)
    {
      const std::string field = "steps[" + std::to_string(i) + "]";
      const json& s = steps[i];
      if (!s.is_object())
      {
        Fail(source, field, "must be an object");
      }
      CheckKeys(s, { "type", "enabled", "parts", "parameters" }, field, source);
      PipelineStep step;
      if (!s.contains("type"))
      {
        Fail(source, field + ".type", "missing");
      }
      step.Type = String(s["type"], field + ".type", source);
      if (s.contains("enabled"))
      {
        if (!s["enabled"].is_boolean())
        {
          Fail(source, field + ".enabled", "must be true or false");
        }
        step.Enabled = s["enabled"].get<bool>();
      }
      if (s.contains("parts"))
      {
        step.Parts = StringList(s["parts"], field + ".parts", source);
      }
      if (s.contains("parameters"))
      {
        const json& params = s["parameters"];
        if (!params.is_object())
        {
          Fail(source, field + ".parameters", "must be an object");
        }
        for (auto it = params.begin(); it != params.end(); ++it)
        {
          step.Parameters[it.key()] = Value(it.value(), field + ".parameters." + it.key(), source);
        }
      }
      p.Steps.push_back(std::move(step));
    }
  }
  if (j.contains("view"))
  {
    const json& v = j["view"];
    if (!v.is_object())
    {
      Fail(source, "view", "must be an object");
    }
    CheckKeys(v,
      { "width", "height", "style", "labels", "hidden", "colors", "targets", "emphasis",
        "highlight", "cut_color", "camera" },
      "view", source);
    if (v.contains("width"))
    {
      p.View.Width = Size(v["width"], "view.width", source);
    }
    if (v.contains("height"))
    {
      p.View.Height = Size(v["height"], "view.height", source);
    }
    if (v.contains("style"))
    {
      p.View.Style = String(v["style"], "view.style", source);
      if (p.View.Style != "plain" && p.View.Style != "illustrative")
      {
        Fail(source, "view.style",
          "must be \"plain\" or \"illustrative\", not \"" + p.View.Style + "\"");
      }
    }
    if (v.contains("labels"))
    {
      if (!v["labels"].is_boolean())
      {
        Fail(source, "view.labels", "must be true or false");
      }
      p.View.Labels = v["labels"].get<bool>();
    }
    if (v.contains("hidden"))
    {
      p.View.Hidden = StringList(v["hidden"], "view.hidden", source);
    }
    if (v.contains("targets"))
    {
      p.View.Targets = StringList(v["targets"], "view.targets", source);
    }
    if (v.contains("emphasis"))
    {
      p.View.Emphasis = String(v["emphasis"], "view.emphasis", source);
      if (p.View.Emphasis != "auto" && p.View.Emphasis != "colour" &&
        p.View.Emphasis != "outline" && p.View.Emphasis != "none")
      {
        Fail(source, "view.emphasis",
          "must be \"auto\", \"colour\", \"outline\" or \"none\", not \"" + p.View.Emphasis + "\"");
      }
    }
    for (const char* key : { "highlight", "cut_color" })
    {
      if (!v.contains(key) || v[key].is_null())
      {
        continue;
      }
      const std::string field = std::string("view.") + key;
      const PipelineValue c = Value(v[key], field, source);
      if (c.Type != PipelineValue::Kind::Vector || c.Vector.size() != 3 ||
        !std::all_of(c.Vector.begin(), c.Vector.end(), [](double x) { return x >= 0 && x <= 1; }))
      {
        Fail(source, field, "must be [r, g, b] with each in [0, 1]");
      }
      (std::string(key) == "highlight" ? p.View.Highlight : p.View.CutColor) =
        std::array<double, 3>{ c.Vector[0], c.Vector[1], c.Vector[2] };
    }
    if (v.contains("colors"))
    {
      if (!v["colors"].is_object())
      {
        Fail(source, "view.colors", "must be an object of part name: [r, g, b]");
      }
      for (auto it = v["colors"].begin(); it != v["colors"].end(); ++it)
      {
        const std::string field = "view.colors." + it.key();
        const PipelineValue c = Value(it.value(), field, source);
        if (c.Type != PipelineValue::Kind::Vector)
        {
          Fail(source, field, "must be [r, g, b]");
        }
        for (double x : c.Vector)
        {
          if (x < 0 || x > 1)
          {
            Fail(source, field, "components must be in [0, 1]");
          }
        }
        p.View.Colors[it.key()] = c.Vector;
      }
    }
    if (v.contains("camera"))
    {
      try
      {
        p.View.Camera = ParseCamera(v["camera"].dump(), source);
      }
      catch (const InputError& e)
      {
        Fail(source, "view.camera", e.Problem());
      }
    }
  }
  return p;
}

Pipeline ReadPipeline(const std::string& path)
{
  // As rig files: at most 64 MiB (a pipeline is a few kilobytes), errors name the file.
  return ParsePipeline(ReadFileBytes(path, size_t(64) << 20), path);
}

std::string PipelineToJson(const Pipeline& p)
{
  nlohmann::ordered_json j;
  j["version"] = Pipeline::CurrentVersion;
  j["source"] = { { "model", p.Model } };
  if (!p.Rig.empty())
  {
    j["rig"] = p.Rig;
  }
  j["steps"] = nlohmann::ordered_json::array();
  for (const PipelineStep& s : p.Steps)
  {
    nlohmann::ordered_json step;
    step["type"] = s.Type;
    step["enabled"] = s.Enabled;
    if (!s.Parts.empty())
    {
      step["parts"] = s.Parts;
    }
    step["parameters"] = nlohmann::ordered_json::object();
    for (const auto& kv : s.Parameters)
    {
      step["parameters"][kv.first] = ValueToJson(kv.second);
    }
    j["steps"].push_back(step);
  }
  nlohmann::ordered_json view;
  view["width"] = p.View.Width;
  view["height"] = p.View.Height;
  view["style"] = p.View.Style;
  view["labels"] = p.View.Labels;
  view["hidden"] = p.View.Hidden;
  view["targets"] = p.View.Targets;
  view["emphasis"] = p.View.Emphasis;
  if (p.View.Highlight)
  {
    view["highlight"] = { (*p.View.Highlight)[0], (*p.View.Highlight)[1], (*p.View.Highlight)[2] };
  }
  if (p.View.CutColor)
  {
    view["cut_color"] = { (*p.View.CutColor)[0], (*p.View.CutColor)[1], (*p.View.CutColor)[2] };
  }
  view["colors"] = nlohmann::ordered_json::object();
  for (const auto& kv : p.View.Colors)
  {
    view["colors"][kv.first] = { kv.second[0], kv.second[1], kv.second[2] };
  }
  if (p.View.Camera)
  {
    view["camera"] = nlohmann::ordered_json::parse(CameraToJson(*p.View.Camera));
  }
  j["view"] = view;
  return j.dump(2) + "\n";
}

void WritePipeline(const Pipeline& pipeline, const std::string& path)
{
  AtomicWriteBytes(path, PipelineToJson(pipeline));
}

std::string ResolvePipelinePath(const std::string& pipelineFile, const std::string& path)
{
  const std::filesystem::path p(path);
  if (path.empty() || p.is_absolute())
  {
    return path;
  }
  return (std::filesystem::path(pipelineFile).parent_path() / p).lexically_normal().string();
}

} // namespace cw
