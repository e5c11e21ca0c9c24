# Writes the commit the sources are at into OUTPUT, touching it only when the commit changed,
# so that a new commit recompiles one file instead of every target (run at every build).
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE CABLENET_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT CABLENET_COMMIT)
  set(CABLENET_COMMIT unknown)
endif()
configure_file(${SOURCE_DIR}/core/build_info.cpp.in ${OUTPUT} @ONLY)
