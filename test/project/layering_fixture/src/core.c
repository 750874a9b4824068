int fixture_core(void) { return 0; }
