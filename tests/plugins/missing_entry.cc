// A library that is not a plugin: it exports no haptex_plugin_entry (nothing at all, in fact,
// since plugins are built with hidden visibility). The host must report the missing entry point.
int haptex_test_missing_entry_marker() { return 42; }
