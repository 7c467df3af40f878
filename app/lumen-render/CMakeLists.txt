lumen_add_executable(lumen-render
  SOURCES main.cxx
  LINK lumen::Views)
