# Warnings as errors on our own code only; third-party headers come in as SYSTEM includes.
add_library(shapeflow_warnings INTERFACE)
target_compile_options(shapeflow_warnings INTERFACE -Wall -Wextra -Werror)

add_library(shapeflow_sanitize INTERFACE)
if(SHAPEFLOW_SANITIZE)
  # GCC documents that the sanitizers' instrumentation makes -Wmaybe-uninitialized report false
  # positives (here inside std::variant); the release build keeps the warning as an error.
  target_compile_options(shapeflow_sanitize INTERFACE -fsanitize=address,undefined
                                                      -fno-omit-frame-pointer -fno-sanitize-recover=all
                                                      -Wno-maybe-uninitialized)
  target_link_options(shapeflow_sanitize INTERFACE -fsanitize=address,undefined)
endif()

# Every target of ours links this: warnings plus the sanitizer flags of the configuration.
add_library(shapeflow_options INTERFACE)
target_link_libraries(shapeflow_options INTERFACE shapeflow_warnings shapeflow_sanitize)
target_include_directories(shapeflow_options INTERFACE ${PROJECT_SOURCE_DIR})
