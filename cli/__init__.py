"""tamkit's command-line front end (installed as the package ``tamkit_cli``)."""
