// The target that builds tests/precompiled.hpp once for every test binary; it has no tests of
// its own (gtest_main runs none).
