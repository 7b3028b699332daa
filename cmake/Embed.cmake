# vh_embed(TARGET name FILES a b ...): builds a static library whose
# vh::data::file(name) returns the bytes of each listed file, so the binary needs
# no data files beside it. The files are re-embedded whenever they change.
set(VH_EMBED_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/EmbedFiles.cmake)

function(vh_embed target)
  cmake_parse_arguments(ARG "" "" "FILES" ${ARGN})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${target}_embedded.cpp)
  set(abs_files "")
  foreach(f IN LISTS ARG_FILES)
    list(APPEND abs_files ${CMAKE_CURRENT_SOURCE_DIR}/${f})
  endforeach()
  string(REPLACE ";" "|" joined "${abs_files}")
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out} "-DINPUTS=${joined}" -P ${VH_EMBED_SCRIPT}
    DEPENDS ${abs_files} ${VH_EMBED_SCRIPT}
    COMMENT "Embedding data files"
    VERBATIM)
  set(${target}_EMBEDDED_SOURCE ${out} PARENT_SCOPE)
endfunction()
