# Writes the man page swarmsim.1 from the built binary's own help text, at build time (cmake -P):
# with help2man when it is found, else as a plain page of the same text. Either way the page has
# the top-level usage and, for every command `swarmsim --help` lists, the whole output of
# `swarmsim COMMAND --help`; the build fails when a listed command has no help of its own.
#   -DSWARMSIM=path of the binary  -DOUT=page to write  -DVERSION=x.y.z  -DHELP2MAN=path or empty

# roff_text(VAR TEXT): TEXT as literal roff lines (backslashes, leading dots and quotes escaped),
# ending with a newline.
function(roff_text var text)
  string(REPLACE "\\" "\\e" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  if(NOT text MATCHES "\n$")
    string(APPEND text "\n")
  endif()
  set(${var} "${text}" PARENT_SCOPE)
endfunction()

# 1 - The top-level usage and the commands it lists: lines "  NAME  what it does" (continuation
# lines are indented further).
execute_process(COMMAND "${SWARMSIM}" --help OUTPUT_VARIABLE usage RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "man page: '${SWARMSIM} --help' exited with ${rc}")
endif()
string(REGEX MATCHALL "\n  [a-z]+ " lines "\n${usage}")
set(commands "")
foreach(line IN LISTS lines)
  string(STRIP "${line}" command)
  list(APPEND commands "${command}")
endforeach()
if(NOT commands)
  message(FATAL_ERROR "man page: no commands found in '${SWARMSIM} --help'")
endif()

# 2 - One section per command: its own --help, which must be its usage.
set(sections "")
foreach(command IN LISTS commands)
  execute_process(COMMAND "${SWARMSIM}" ${command} --help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR NOT help MATCHES "^usage: swarmsim ${command}")
    message(FATAL_ERROR "man page: '${SWARMSIM} ${command} --help' (exit ${rc}) does not print "
                        "the usage of '${command}', which 'swarmsim --help' lists")
  endif()
  roff_text(help "${help}")
  string(APPEND sections ".SS \"swarmsim ${command}\"\n.nf\n${help}.fi\n")
endforeach()

set(name "plan drone-swarm paths, fly them in MuJoCo, record and compare")
set(synopsis ".B swarmsim\n\\fICOMMAND\\fR \\fISCENE\\fR [\\fIoptions\\fR]\n")
roff_text(top "${usage}")
set(description ".nf\n${top}.fi\n")
if(HELP2MAN)
  # 3a - help2man makes the page (header, footer, its own layout); the usage goes in verbatim (its
  # paragraph rules split the indented continuation lines) and the commands as a section. The
  # version is the project's (`--version` names MuJoCo's too).
  get_filename_component(dir "${OUT}" DIRECTORY)
  set(include "${dir}/swarmsim.h2m")
  file(WRITE "${include}"
       "[SYNOPSIS]\n${synopsis}[=DESCRIPTION]\n${description}[COMMANDS]\n${sections}")
  execute_process(COMMAND "${HELP2MAN}" --no-info --section 1 --name "${name}"
                          --version-string "swarmsim ${VERSION}"
                          --include "${include}" --output "${OUT}.partial" "${SWARMSIM}"
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "man page: help2man failed (exit ${rc})")
  endif()
else()
  # 3b - The same text as a plain page.
  file(WRITE "${OUT}.partial"
       ".TH SWARMSIM 1 \"\" \"swarmsim ${VERSION}\" \"User Commands\"\n"
       ".SH NAME\nswarmsim \\- ${name}\n"
       ".SH SYNOPSIS\n${synopsis}"
       ".SH DESCRIPTION\n${description}"
       ".SH COMMANDS\n${sections}")
endif()
file(RENAME "${OUT}.partial" "${OUT}")
