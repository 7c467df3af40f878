#include "lumenRenderingCapabilities.h"

const char* lumen::ToString(Classification mode)
{
  return mode == Classification::Pre ? "pre" : "post";
}

const char* lumen::ToString(GradientMode mode)
{
  return mode == GradientMode::Central ? "central" : "forward";
}

bool lumen::FromString(const std::string& text, Classification& mode)
{
  if (text == "pre" || text == "post")
  {
    mode = text == "pre" ? Classification::Pre : Classification::Post;
    return true;
  }
  return false;
}

bool lumen::FromString(const std::string& text, GradientMode& mode)
{
  if (text == "central" || text == "forward")
  {
    mode = text == "central" ? GradientMode::Central : GradientMode::Forward;
    return true;
  }
  return false;
}
