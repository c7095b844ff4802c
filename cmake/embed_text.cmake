# rummage_embed_text(<out_var> <symbol> <file>): generates a .cc that defines
#   extern const char* const <symbol>;  holding the file's text,
# so the binary carries its plotting scripts and needs no install-path lookup at run time.
function(rummage_embed_text out_var symbol file)
  set(input "${CMAKE_CURRENT_SOURCE_DIR}/${file}")
  set(output "${CMAKE_CURRENT_BINARY_DIR}/embedded_${symbol}.cc")
  add_custom_command(
    OUTPUT "${output}"
    COMMAND ${CMAKE_COMMAND} -DINPUT=${input} -DOUTPUT=${output} -DSYMBOL=${symbol}
            -P "${PROJECT_SOURCE_DIR}/cmake/embed_text_run.cmake"
    DEPENDS "${input}" "${PROJECT_SOURCE_DIR}/cmake/embed_text_run.cmake"
    VERBATIM)
  set(${out_var} "${output}" PARENT_SCOPE)
endfunction()
