lumen_add_executable(lumen-convert
  SOURCES main.cxx
  LINK lumen::IO)
