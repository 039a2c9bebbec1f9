// Defaults the sanitizer runtimes read at start-up, linked into every program of a
// VANTAGE_SANITIZE build (cmake/VantageOptions.cmake). The environment's ASAN_OPTIONS,
// LSAN_OPTIONS and UBSAN_OPTIONS still override them.

extern "C" {

// Leaks inside third-party libraries that the project cannot free, one entry per library with
// its reason. Never a project function: a leak of ours must fail the run.
const char* __lsan_default_suppressions() {  // NOLINT(readability-identifier-naming)
  return
      // Mesa's OSMesa (software OpenGL, the snapshot renderer) keeps its driver state (the
      // gallium screen, compiled shaders, the glapi dispatch table) in process-wide singletons
      // that OSMesaDestroyContext does not free, by design: they live until exit.
      "leak:libOSMesa.so\n";
}

// A UBSan report prints its stack (the build makes every report fatal: -fno-sanitize-recover).
const char* __ubsan_default_options() {  // NOLINT(readability-identifier-naming)
  return "print_stacktrace=1";
}

}  // extern "C"
