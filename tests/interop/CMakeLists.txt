# Interop (DESIGN §7): Fast DDS and Cyclone DDS probes built from the same idl/ files; for every topic type a
# sample crosses Fast→Fast, Fast→Cyclone and Cyclone→Fast in separate processes with every field bitwise equal.
ffsim_add_executable(ffsim-probe-fast SOURCES fast_probe.cpp DEPS ffsim_bus CLI11::CLI11)

if(FFSIM_BUILD_INTEROP)
  find_program(IDLC idlc REQUIRED)
  set(c_gen ${PROJECT_BINARY_DIR}/gen/idl_c)
  set(c_sources "")
  set(idlc_commands "")
  foreach(stem IN LISTS FFSIM_IDL_FILES)
    list(APPEND c_sources ${c_gen}/${stem}.c)
    list(APPEND idlc_commands COMMAND ${CMAKE_COMMAND} -E chdir ${c_gen}
         ${IDLC} -l c -x final -I ${PROJECT_SOURCE_DIR}/idl ${PROJECT_SOURCE_DIR}/idl/${stem}.idl)
  endforeach()
  add_custom_command(
    OUTPUT ${c_sources}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${c_gen}
    ${idlc_commands}
    DEPENDS ${FFSIM_IDL_PATHS}
    COMMENT "idlc: idl/*.idl for the Cyclone probes"
    VERBATIM)
  add_executable(ffsim-probe-cyclone cyclone_probe.c ${c_sources} ${FFSIM_IDL_C_REFLECT_DIR}/ffsim_reflect_c.c
                                     ${FFSIM_QOS_C_HEADER})
  target_include_directories(ffsim-probe-cyclone PRIVATE ${c_gen} ${FFSIM_IDL_C_REFLECT_DIR} ${PROJECT_BINARY_DIR}/gen/qos)
  target_compile_options(ffsim-probe-cyclone PRIVATE -Wall -Wextra)
  target_link_libraries(ffsim-probe-cyclone PRIVATE CycloneDDS::ddsc m)
  set_target_properties(ffsim-probe-cyclone PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin
                                                       C_STANDARD 11)
  add_dependencies(ffsim-probe-cyclone ffsim_qos_generated ffsim_idl_reflect)

  set(isolated ${PROJECT_SOURCE_DIR}/tests/support/isolated.sh)
  set(pair ${CMAKE_CURRENT_SOURCE_DIR}/run_pair.sh)
  # Every type that is carried by a topic (nested-only types are checked inside them).
  set(FFSIM_TOPIC_TYPES Ready SensorFrame Actuation StepStatus GroundStep TruthFrame NavState
                        Housekeeping ManeuverReport CommandAck ArchiveWatermark ChiefAssignment FormationGuidance
                        Command OperatorRequest OperatorReply)
  foreach(t IN LISTS FFSIM_TOPIC_TYPES)
    foreach(dir fast:fast fast:cyclone cyclone:fast)
      string(REPLACE ":" ";" ends ${dir})
      list(GET ends 0 w)
      list(GET ends 1 r)
      add_test(NAME interop_${w}_to_${r}_${t} COMMAND ${isolated} ${pair} ${PROJECT_BINARY_DIR}/bin ${w} ${r} ffsim::${t})
      set_tests_properties(interop_${w}_to_${r}_${t} PROPERTIES LABELS interop TIMEOUT 60)
    endforeach()
  endforeach()
endif()

if(FFSIM_BUILD_INTEROP)
  add_test(NAME interop_loopback_only COMMAND ${isolated} ${CMAKE_CURRENT_SOURCE_DIR}/loopback_only.sh
                                              ${PROJECT_BINARY_DIR}/bin)
  add_test(NAME interop_topic_cli_with_cyclone COMMAND ${isolated} ${CMAKE_CURRENT_SOURCE_DIR}/topic_cli.sh
                                                       ${PROJECT_BINARY_DIR}/bin)
  set_tests_properties(interop_loopback_only interop_topic_cli_with_cyclone PROPERTIES LABELS interop TIMEOUT 90)
endif()
