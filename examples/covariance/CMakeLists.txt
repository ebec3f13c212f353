# guided_matching: tft_transfer_point_cov on Model House 000-001-002 (read
# from TFT_DATA_DIR, see ../realdata); plot_ellipses.py draws its CSVs
# (the README's covariance figure, docs/covariance_ellipses.png).
set(VGG ${CMAKE_CURRENT_SOURCE_DIR}/../realdata)
add_executable(guided_matching guided_matching.c ${VGG}/table.c
               ${VGG}/dataset.c ${VGG}/discover.c ${VGG}/triple.c)
target_include_directories(guided_matching PRIVATE ${VGG})
target_compile_options(guided_matching PRIVATE ${TFT_WARN})
target_link_libraries(guided_matching PRIVATE trifocal m)
if(EXISTS "${TFT_DATA_DIR}")
  add_test(NAME guided_matching COMMAND guided_matching ${TFT_DATA_DIR}
           --check)
endif()
