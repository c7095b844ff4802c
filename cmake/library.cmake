# rummage_library(NAME source...): the library rummage_NAME with its alias rummage::NAME (its export name NAME), the
# C++ standard its headers need passed on to whoever links it, and the project's warnings. Shared or static as
# BUILD_SHARED_LIBS says (the top-level CMakeLists.txt defaults it to shared).
function(rummage_library name)
  add_library(rummage_${name} ${ARGN})
  add_library(rummage::${name} ALIAS rummage_${name})
  set_target_properties(rummage_${name} PROPERTIES EXPORT_NAME ${name})
  target_compile_features(rummage_${name} PUBLIC cxx_std_20)
  rummage_set_warnings(rummage_${name})
endfunction()
