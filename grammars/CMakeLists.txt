# The project's own grammars are compiled into build/share/<name>.ecgt by the normal build
# (added once ecgc can build tables).
