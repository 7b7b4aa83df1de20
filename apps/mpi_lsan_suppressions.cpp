// Open MPI keeps allocations until the process exits (its component registries, PMIx,
// hwloc topology), so LeakSanitizer would report memory that is not ours at the end of
// every rank of a sanitizer build. LeakSanitizer reads this hook at start-up; outside
// sanitizer builds it is an unused function.

extern "C" const char* __lsan_default_suppressions() {
  return "leak:libmpi.so\nleak:libopen-pal.so\nleak:libopen-rte.so\nleak:libpmix.so\nleak:libhwloc.so\n"
         "leak:libevent\n";
}
