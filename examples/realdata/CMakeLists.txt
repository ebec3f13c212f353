# vgg_triples: libtrifocal on the Oxford VGG multi-view data. The data are not
# shipped: the program reads the folder given as its argument (or $TFT_DATA_DIR).
if(DEFINED ENV{TFT_DATA_DIR})
  set(TFT_DATA_DIR_DEFAULT "$ENV{TFT_DATA_DIR}")
else()
  set(TFT_DATA_DIR_DEFAULT "${PROJECT_SOURCE_DIR}/../shared/data")
endif()
set(TFT_DATA_DIR "${TFT_DATA_DIR_DEFAULT}" CACHE PATH
    "Folder of the Oxford VGG multi-view sets (model_house, corridor, ...)")

add_executable(vgg_triples vgg_triples.c table.c dataset.c discover.c
               triple.c reference.c run.c report.c)
target_compile_options(vgg_triples PRIVATE ${TFT_WARN})
target_link_libraries(vgg_triples PRIVATE trifocal m)

if(EXISTS "${TFT_DATA_DIR}")
  add_test(NAME vgg_triples COMMAND vgg_triples ${TFT_DATA_DIR})
  # lines alone: none refused as degenerate (line Sampson noise estimate)
  add_test(NAME vgg_lines_only COMMAND vgg_triples --lines-only
           ${TFT_DATA_DIR})
  add_test(NAME vgg_discover COMMAND sh
           ${CMAKE_CURRENT_SOURCE_DIR}/check_discover.sh
           $<TARGET_FILE:vgg_triples> ${TFT_DATA_DIR}
           ${CMAKE_CROSSCOMPILING_EMULATOR})
endif()

# robust_house: tft_solve_robust on Model House 000-001-002.
add_executable(robust_house robust_house.c table.c dataset.c discover.c
               triple.c)
target_compile_options(robust_house PRIVATE ${TFT_WARN})
target_link_libraries(robust_house PRIVATE trifocal m)
if(EXISTS "${TFT_DATA_DIR}")
  add_test(NAME robust_house COMMAND robust_house ${TFT_DATA_DIR})
endif()
