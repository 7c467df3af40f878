lumen_add_executable(lumen-info
  SOURCES main.cxx
  LINK lumen::IO VTK::jsoncpp)
