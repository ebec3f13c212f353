# The core, one folder per layer (src/README.md), one purpose per file.
# The minimal core (TFT_MINIMAL) leaves out the sources minimal.txt lists
# and builds the layers' left_out.c in their place; the full one skips those.
set(TFT_LAYERS base mem linalg geom lm pipeline robust api)
set(TFT_CORE_SOURCES)
foreach(layer ${TFT_LAYERS})
  file(GLOB layer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.c)
  list(APPEND TFT_CORE_SOURCES ${layer_sources})
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/minimal.txt)
if(TFT_MINIMAL)
  file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/minimal.txt TFT_MINIMAL_OUT
       REGEX "^[^#]")
  foreach(pattern ${TFT_MINIMAL_OUT})
    file(GLOB out_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${pattern})
    if(out_sources)
      list(REMOVE_ITEM TFT_CORE_SOURCES ${out_sources})
    endif()
  endforeach()
else()
  list(FILTER TFT_CORE_SOURCES EXCLUDE REGEX "/left_out\\.c$")
endif()

add_library(trifocal_obj OBJECT ${TFT_CORE_SOURCES})
target_include_directories(trifocal_obj PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(trifocal_obj PRIVATE TFT_BUILDING
  $<$<BOOL:${TFT_MINIMAL}>:TFT_MINIMAL>)
target_compile_options(trifocal_obj PRIVATE ${TFT_WARN})
set_target_properties(trifocal_obj PROPERTIES POSITION_INDEPENDENT_CODE ON
  C_VISIBILITY_PRESET hidden)
target_link_libraries(trifocal_obj PRIVATE PkgConfig::LAPACKE PkgConfig::OPENBLAS)

add_library(trifocal SHARED $<TARGET_OBJECTS:trifocal_obj>)
target_include_directories(trifocal PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(trifocal PRIVATE PkgConfig::LAPACKE PkgConfig::OPENBLAS m)
set_target_properties(trifocal PROPERTIES VERSION ${PROJECT_VERSION}
  SOVERSION ${TFT_ABI_VERSION} C_VISIBILITY_PRESET hidden)
target_link_options(trifocal PRIVATE
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/trifocal.map -Wl,--no-undefined)
set_property(TARGET trifocal APPEND PROPERTY LINK_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/trifocal.map)

add_library(trifocal_static STATIC $<TARGET_OBJECTS:trifocal_obj>)
set_target_properties(trifocal_static PROPERTIES OUTPUT_NAME trifocal)
target_include_directories(trifocal_static PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(trifocal_static PUBLIC PkgConfig::LAPACKE PkgConfig::OPENBLAS m)

# Internal access (the layers' headers) for tests and benchmarks: link the
# static library and add this include directory.
add_library(trifocal_internal INTERFACE)
target_include_directories(trifocal_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(trifocal_internal INTERFACE trifocal_static)

# Synthetic scenes (not part of the library's ABI): tests, benchmarks, demo.
add_library(tftsynth STATIC synth/scene.c synth/rng.c)
target_include_directories(tftsynth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/synth)
target_compile_options(tftsynth PRIVATE ${TFT_WARN})
target_link_libraries(tftsynth PUBLIC m)
