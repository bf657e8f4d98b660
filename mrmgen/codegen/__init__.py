"""Generators: CasADi model C, the Jinja-rendered controller, build files and target program, written as one folder."""
