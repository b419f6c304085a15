# ad tests
