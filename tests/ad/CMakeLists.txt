# tests for ad
