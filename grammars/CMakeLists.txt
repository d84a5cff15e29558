# The project's own grammars, compiled by ecgc into build/share/<name>.ecgt as part of the
# normal build, so that the runtime has embedded defaults (ecg --lang en|es).

# construe_grammar(NAME PREFS DEPENDS_GLOBS...): build/share/NAME.ecgt from PREFS; rebuilt
# when any file matching the globs changes. The build fails on any lint error or warning.
function(construe_grammar name prefs)
  set(deps)
  foreach(pattern ${ARGN})
    file(GLOB_RECURSE found CONFIGURE_DEPENDS ${pattern})
    list(APPEND deps ${found})
  endforeach()
  set(out ${CONSTRUE_SHARE_DIR}/${name}.ecgt)
  # The list, for tests/test_grammar_package.cpp: every file ecgc reads for the table must be
  # one of these, or an edit to it would not rebuild the table.
  list(JOIN deps "\n" deps_text)
  file(WRITE ${CMAKE_BINARY_DIR}/grammars/${name}.deps "${prefs}\n${deps_text}\n")
  add_custom_command(
    OUTPUT ${out}
    COMMAND ecgc build ${prefs} -o ${out} --Werror
    DEPENDS ecgc ${prefs} ${deps}
    COMMENT "ecgc build ${name}"
    VERBATIM)
  add_custom_target(grammar_${name} ALL DEPENDS ${out})
endfunction()

# A task's grammar reads its own folder, the general package of its language
# (grammars/<lang>-general), the language-independent grammars/general, the task's shared
# folder (grammars/robot, grammars/solitaire: ontology, meaning schemas and templates), and
# the token files of both (grammars/README.md).
foreach(task robot solitaire)
  foreach(lang en es)
    set(g ${lang}-${task})
    construe_grammar(${g} ${CMAKE_CURRENT_SOURCE_DIR}/${g}/${g}.prefs
                     ${CMAKE_CURRENT_SOURCE_DIR}/${g}/*
                     ${CMAKE_CURRENT_SOURCE_DIR}/${lang}-general/*
                     ${CMAKE_CURRENT_SOURCE_DIR}/general/*
                     ${CMAKE_CURRENT_SOURCE_DIR}/${task}/*
                     ${CMAKE_SOURCE_DIR}/tokens/${g}*
                     ${CMAKE_SOURCE_DIR}/tokens/${lang}-general*)
  endforeach()
endforeach()
