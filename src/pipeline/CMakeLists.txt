# Data types shared by the pipeline (simulate/analyse) and the campaign runner: the contract between them.
add_library(ttlsim_pipeline_types INTERFACE)
add_library(ttlsim::pipeline_types ALIAS ttlsim_pipeline_types)
target_include_directories(ttlsim_pipeline_types INTERFACE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ttlsim_pipeline_types INTERFACE ttlsim::core)
