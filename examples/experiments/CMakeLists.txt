# paper_graphs: the paper's Graphs 1-5 (Section 7) from seeded synthetic
# trials. figures/ holds the committed CSVs and PNGs (plot_graphs.py).
add_executable(paper_graphs paper_graphs.c trial.c stats.c table.c csv.c
               check.c)
target_compile_options(paper_graphs PRIVATE ${TFT_WARN})
target_link_libraries(paper_graphs PRIVATE trifocal tftsynth m)

# Quick mode: 5 trials per level; fails if a solve or refinement up to 5 px
# fails, or a refined cost exceeds the linear one.
add_test(NAME paper_graphs_quick
         COMMAND paper_graphs --trials 5 --check
                 --out ${CMAKE_CURRENT_BINARY_DIR})

# weighting: equations and weights of the linear estimate (the default).
add_subdirectory(weighting)
