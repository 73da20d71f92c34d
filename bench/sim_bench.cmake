add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE toile_sim toile_warnings benchmark::benchmark)
