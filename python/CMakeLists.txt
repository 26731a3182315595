# The Python package creepdem (docs/python.md): the pybind11 module _creepdem over the C++ floors, and
# the pure-Python part of the package next to it in build/<kind>/python/creepdem/.
pybind11_add_module(_creepdem MODULE NO_EXTRAS  # no LTO: a faster build, the hot code is in the floors
  bindings/module.cpp
  bindings/scenario.cpp
  bindings/specimen.cpp
  bindings/world.cpp
  bindings/lab_test.cpp
  bindings/analytic.cpp
  bindings/lab_fit.cpp
)
target_link_libraries(_creepdem PRIVATE creepdem_lib)
set(package_dir ${PROJECT_BINARY_DIR}/python/creepdem)
set_target_properties(_creepdem PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
creepdem_set_warnings(_creepdem)

# The .py files are copied at configure time; editing one re-runs the configure step on the next build.
file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/creepdem/*.py)
foreach(source ${package_sources})
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${package_dir}/${name} COPYONLY)
endforeach()
