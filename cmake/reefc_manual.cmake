# Writes reefc's man page (reefc.1) and its bash completion (reefc.bash) from reefc's own
# --help, so neither can fall behind the options: run after every link of reefc with
#   cmake -DREEFC=path/to/reefc -DOUT_DIR=dir -P reefc_manual.cmake
function(help_of out)
  execute_process(COMMAND ${REEFC} ${ARGN} --help OUTPUT_VARIABLE text RESULT_VARIABLE code)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "reefc ${ARGN} --help exited with ${code}")
  endif()
  string(REPLACE "${REEFC}" "reefc" text "${text}")  # the usage line names the built binary's path
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# roff: backslashes doubled, and a line that starts with . or ' kept as text.
function(roff_of out text)
  string(REPLACE "\\" "\\e" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

help_of(top)
execute_process(COMMAND ${REEFC} --version OUTPUT_VARIABLE version OUTPUT_STRIP_TRAILING_WHITESPACE)
# The subcommands: the indented names under "Subcommands:".
string(FIND "${top}" "\nSubcommands:\n" at)
if(at LESS 0)
  message(FATAL_ERROR "reefc --help lists no subcommands")
endif()
string(SUBSTRING "${top}" ${at} -1 listing)
string(REGEX MATCHALL "\n  [a-z]+ " names "${listing}")
set(subs "")
foreach(n ${names})
  string(STRIP "${n}" n)
  list(APPEND subs ${n})
endforeach()

string(REGEX REPLACE "\n.*" "" summary "${top}")
string(REGEX REPLACE "^reefc: " "" summary "${summary}")
roff_of(top_roff "${top}")
set(man ".TH REEFC 1 \"\" \"${version}\" \"User Commands\"\n.SH NAME\nreefc \\- ${summary}\n.SH SYNOPSIS\n")
foreach(s ${subs})
  string(APPEND man ".B reefc ${s}\n[\\fIOPTIONS\\fR]\n.br\n")
endforeach()
string(APPEND man ".SH DESCRIPTION\n.nf\n${top_roff}.fi\n")
set(completion_cases "")
foreach(s ${subs})
  help_of(sub ${s})
  roff_of(sub_roff "${sub}")
  string(TOUPPER "${s}" upper)
  string(APPEND man ".SH \"REEFC ${upper}\"\n.nf\n${sub_roff}.fi\n")
  # Its options: every -x or --long at the start of an indented help line.
  string(REGEX MATCHALL "\n  -[^ \n]+" lines "${sub}")
  set(options "")
  foreach(l ${lines})
    string(STRIP "${l}" l)
    string(REPLACE "," ";" parts "${l}")
    foreach(p ${parts})
      if(p MATCHES "^-")
        string(APPEND options " ${p}")
      endif()
    endforeach()
  endforeach()
  string(STRIP "${options}" options)
  string(APPEND completion_cases "    ${s}) opts=\"${options}\" ;;\n")
endforeach()
string(APPEND man ".SH \"SEE ALSO\"\nThe spec reference, schema/REFERENCE.md, installed in share/reef/.\n")
file(WRITE ${OUT_DIR}/reefc.1 "${man}")

list(JOIN subs " " sub_words)
file(WRITE ${OUT_DIR}/reefc.bash "# bash completion for reefc (${version}), generated from reefc --help.
_reefc() {
  local cur=\${COMP_WORDS[COMP_CWORD]} sub=\"\" opts=\"\" i
  for ((i = 1; i < COMP_CWORD; i++)); do
    case \${COMP_WORDS[i]} in -*) ;; *) sub=\${COMP_WORDS[i]}; break ;; esac
  done
  if [[ -z \$sub ]]; then
    COMPREPLY=(\$(compgen -W \"${sub_words} --help --version\" -- \"\$cur\"))
    return
  fi
  case \$sub in
${completion_cases}  esac
  if [[ \$cur == -* ]]; then
    COMPREPLY=(\$(compgen -W \"\$opts\" -- \"\$cur\"))
  else
    COMPREPLY=(\$(compgen -f -- \"\$cur\"))
  fi
}
complete -o filenames -F _reefc reefc
")
