# filled in by the hostile-input work
