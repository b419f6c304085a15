# tests for studies
