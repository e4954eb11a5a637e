"""Generated controllers: template contexts (C) and the Python runtime copied into packages."""
