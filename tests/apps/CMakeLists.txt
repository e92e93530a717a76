# CLI tests are added with the candela app.
