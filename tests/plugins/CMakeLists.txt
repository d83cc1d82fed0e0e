# Deliberately broken plugins (owned by the plugin_host work).
