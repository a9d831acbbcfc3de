# DAVE-ML 2.0 (ANSI/AIAA S-119) reader/compiler. pugixml stays private: the
# public header (model.hpp) does not expose it.
find_package(pugixml REQUIRED)

add_library(sixdof_daveml STATIC
  loader.cpp
  model.cpp
  units.cpp
)
target_include_directories(sixdof_daveml PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_features(sixdof_daveml PUBLIC cxx_std_20)
if(TARGET pugixml::pugixml)
  target_link_libraries(sixdof_daveml PRIVATE pugixml::pugixml)
else()
  target_link_libraries(sixdof_daveml PRIVATE pugixml)
endif()
