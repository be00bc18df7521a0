// jemalloc's settings for the fracaleido executable (linked when FRACALEIDO_JEMALLOC is on).
//
// Why another allocator: a run's memory is mostly fresh pages. OpenImageIO's static
// constructors, LLVM compiling lavapipe's shaders, and the frame's own buffers each touch tens
// of megabytes once, and on a VM every 4 KiB page fault costs several microseconds. With
// glibc's malloc, a 1280x720 `still` took 32,700 page faults; jemalloc with transparent huge
// pages takes 10,000, and the whole process went 0.89 -> 0.74 s (docs/performance.md).
// glibc can do the same only through GLIBC_TUNABLES=glibc.malloc.hugetlb=1, which has to be in
// the environment before the process starts; jemalloc reads this string at its first call.
//
// jemalloc looks up the global `malloc_conf` (its documented way for a program to set options);
// the executable's definition takes the place of the library's empty default. The kernel
// decides per mapping: with /sys/kernel/mm/transparent_hugepage/enabled at "madvise" (Debian's
// default) these mappings get huge pages, with "never" they do not, and nothing else changes.
extern "C" {
// NOLINTNEXTLINE(cppcoreguidelines-avoid-non-const-global-variables): jemalloc's ABI
const char* malloc_conf = "thp:always,metadata_thp:always";
}
