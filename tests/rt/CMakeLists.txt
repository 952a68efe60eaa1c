# Runtime tests. rt_core_test needs no RouDi; the bus tests start one and hold the "roudi" lock.
picopilot_add_test(rt_core_test
  SOURCES histogram_test.cpp cycle_timer_test.cpp sim_clock_test.cpp lockstep_test.cpp
          realtime_executor_test.cpp log_test.cpp mempool_test.cpp
  LIBS picopilot_rt)
picopilot_add_test(rt_bus_test
  SOURCES bus_test.cpp bus_executor_test.cpp
  LIBS picopilot_rt ROUDI)
picopilot_add_test(rt_bus_process_test
  SOURCES bus_process_test.cpp
  LIBS picopilot_rt ROUDI)
