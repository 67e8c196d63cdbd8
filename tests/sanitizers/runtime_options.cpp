// Linked into every executable of a sanitizer build (-DLAMBERT_SANITIZE=..., see
// cmake/Warnings.cmake): lambert itself and every test, so that a test, the lambert processes it
// starts and a run by hand all behave the same, with no environment variables to set.
//
// 1. Default runtime options (an ASAN_OPTIONS/LSAN_OPTIONS/UBSAN_OPTIONS variable, when set, is
//    applied after these and wins): leak checking on, the suppression files next to this one,
//    UBSan stack traces.
// 2. dlclose() does nothing. The Vulkan loader unloads the driver (lavapipe), LLVM and the
//    validation layer in vkDestroyInstance; LeakSanitizer reports at exit, and frames in an
//    unloaded library print as "<unknown module>", which no suppression can match. Kept mapped,
//    they are named, so lsan.supp can suppress those libraries, and only those, by name.
//    Nothing else changes: no library is loaded twice by lambert or its tests.
#ifndef LAMBERT_SANITIZER_SUPPRESSIONS
#error "LAMBERT_SANITIZER_SUPPRESSIONS must name the folder of lsan.supp and ubsan.supp"
#endif

extern "C" {

const char* __asan_default_options() {
    return "detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1";
}

const char* __lsan_default_options() {
    return "suppressions=" LAMBERT_SANITIZER_SUPPRESSIONS "/lsan.supp:print_suppressions=0";
}

const char* __ubsan_default_options() {
    return "suppressions=" LAMBERT_SANITIZER_SUPPRESSIONS "/ubsan.supp:print_stacktrace=1:halt_on_error=1";
}

int dlclose(void*) { return 0; }

}  // extern "C"
