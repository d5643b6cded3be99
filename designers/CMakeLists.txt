# Every sub-folder with a CMakeLists.txt is a designer family; adding a folder adds a family.
# (designers/common/ is the shared helper library of the optional families, not a family.)
# CONFIGURE_DEPENDS: a new family folder in an already configured build is picked up by the next
# build (CMake re-runs the glob), no manual re-configure needed.
file(GLOB family_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT family_dirs)
foreach(dir ${family_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# Families whose library was not found (ismc_unavailable_designer_family) are registered as
# unavailable, so that asking for one says which Debian package and CMake option enable it.
get_property(unavailable GLOBAL PROPERTY ISMC_UNAVAILABLE_FAMILIES)
set(ISMC_UNAVAILABLE_REGISTRATIONS "")
foreach(entry IN LISTS unavailable)
  string(REPLACE "|" ";" fields "${entry}")
  list(GET fields 0 family)
  list(GET fields 1 package)
  list(GET fields 2 option)
  string(APPEND ISMC_UNAVAILABLE_REGISTRATIONS
         "    r.add_unavailable({\"${family}\", \"${package}\", \"${option}\"});\n")
  message(STATUS "designer family ${family}: not built (install ${package}, -D${option}=ON)")
endforeach()
configure_file(unavailable_families.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/unavailable_families.cpp @ONLY)
add_library(ismc_designer_unavailable STATIC ${CMAKE_CURRENT_BINARY_DIR}/unavailable_families.cpp)
ismc_target_defaults(ismc_designer_unavailable)
target_link_libraries(ismc_designer_unavailable PUBLIC ismc_core)

get_property(families GLOBAL PROPERTY ISMC_DESIGNER_FAMILIES)
list(APPEND families ismc_designer_unavailable)
add_library(ismc_designers INTERFACE)
target_link_libraries(ismc_designers INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,${families}>")
if(TARGET ismc_designer_common)
  target_link_libraries(ismc_designers INTERFACE ismc_designer_common)
endif()
