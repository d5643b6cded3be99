# An ismc designer plugin built outside the ismc source tree, against the installed package:
#   cmake -S examples/out_of_tree_designer -B build/plugin -DCMAKE_PREFIX_PATH=<ismc prefix>
#   cmake --build build/plugin
#   ismc design --plugin build/plugin/libismc_es_plugin.so --designer es --scenario ... --out ...
# See docs/plugins.md.
cmake_minimum_required(VERSION 3.24)
project(ismc_es_plugin LANGUAGES CXX)

find_package(ismc 0.1 REQUIRED)

# A MODULE library is loaded at run time, never linked: its references to ismc code resolve
# against the ismc program that loads it, so it links ismc::plugin_api (headers only).
add_library(ismc_es_plugin MODULE es_designer.cpp)
target_link_libraries(ismc_es_plugin PRIVATE ismc::plugin_api)
set_target_properties(ismc_es_plugin PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden)
