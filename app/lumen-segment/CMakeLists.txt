lumen_add_executable(lumen-segment
  SOURCES main.cxx lumenSegmentArguments.cxx
  LINK lumen::Imaging lumen::IO lumen::Logic)
