// Mesa's OSMesa leaks a few hundred bytes per context even when every GL object and the
// context are destroyed (reproducible with a bare create/make-current/destroy program), so
// sanitizer builds would fail every pixel test on memory that is not ours. LeakSanitizer
// reads this hook at start-up; outside sanitizer builds it is an unused function. Every
// executable that renders compiles this file in (a hook in a static library would not be
// linked).

extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
