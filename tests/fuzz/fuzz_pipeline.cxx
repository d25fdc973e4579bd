// libFuzzer target for pipeline files (io/cwPipeline.h, issue 7): the bytes go straight to
// cw::ParsePipeline, then the result is written back and parsed again. Anything but a pipeline
// or a cw::InputError is a finding, as is a written pipeline that does not parse back equal.
#include "cwPipeline.h"

#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  cw::Pipeline p;
  try
  {
    p = cw::ParsePipeline(text, "fuzz.json");
  }
  catch (const cw::InputError&)
  {
    return 0;
  }
  const std::string again = cw::PipelineToJson(p);
  try
  {
    if (cw::PipelineToJson(cw::ParsePipeline(again, "again.json")) != again)
    {
      std::abort();
    }
  }
  catch (const cw::InputError&)
  {
    std::abort(); // what we write must read back
  }
  return 0;
}
