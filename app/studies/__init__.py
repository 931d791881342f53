"""Studies of a cycle that need both the mechanics that make it and the engine that sizes it."""
