# The accuracy gate CI runs: scenarios/gates.yaml from scratch (a stale batch would hide a change),
# then `ingress gate` on it, which fails naming every gate missed. The report stays in WORK_DIR.
#   cmake -DINGRESS=... -DSCENARIO=... -DWORK_DIR=... -P gates_scenario_test.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND "${INGRESS}" run "${SCENARIO}" --out "${WORK_DIR}" --no-figures
                RESULT_VARIABLE run_result)
if(NOT run_result EQUAL 0)
  message(FATAL_ERROR "ingress run ${SCENARIO} failed (exit ${run_result})")
endif()
execute_process(COMMAND "${INGRESS}" gate "${WORK_DIR}" RESULT_VARIABLE gate_result)
if(NOT gate_result EQUAL 0)
  message(FATAL_ERROR "accuracy gates missed (see above and ${WORK_DIR}/report.md)")
endif()
