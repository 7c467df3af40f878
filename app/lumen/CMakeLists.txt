lumen_add_executable(lumen
  SOURCES
    main.cxx
    lumenMainArguments.cxx
    lumenMainWindow.cxx
  LINK
    lumen::Widgets lumen::IO)
set_target_properties(lumen PROPERTIES AUTOMOC ON)
