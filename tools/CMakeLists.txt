# The tools layer (DESIGN.md §2): file formats, the composition root, experiments and studies,
# and the one executable that links them.
add_subdirectory(io)
add_subdirectory(pipeline)
add_subdirectory(experiments)
add_subdirectory(studies)
add_subdirectory(cli)
