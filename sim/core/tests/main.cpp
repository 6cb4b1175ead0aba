// The unit-test binary's entry point: doctest's own main (third_party/doctest).
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest.h>
