# Every sub-folder with a CMakeLists.txt is a designer family; adding a folder adds a family.
file(GLOB family_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT family_dirs)
foreach(dir ${family_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

get_property(families GLOBAL PROPERTY ISMC_DESIGNER_FAMILIES)
add_library(ismc_designers INTERFACE)
if(families)
  target_link_libraries(ismc_designers INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,${families}>")
endif()
