material: test
source: fixture
recording:
  - id: typo-in-the-list-key
