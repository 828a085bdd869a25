"""The HTTP layer: app factory, dependencies, error handlers, one router per resource."""
