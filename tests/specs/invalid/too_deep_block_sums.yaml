# too deep: 40 sums nested in block style, 80 levels of mappings and lists
version: 1
scene:
  - kind: sum
    children:
      - kind: sum
        children:
          - kind: sum
            children:
              - kind: sum
                children:
                  - kind: sum
                    children:
                      - kind: sum
                        children:
                          - kind: sum
                            children:
                              - kind: sum
                                children:
                                  - kind: sum
                                    children:
                                      - kind: sum
                                        children:
                                          - kind: sum
                                            children:
                                              - kind: sum
                                                children:
                                                  - kind: sum
                                                    children:
                                                      - kind: sum
                                                        children:
                                                          - kind: sum
                                                            children:
                                                              - kind: sum
                                                                children:
                                                                  - kind: sum
                                                                    children:
                                                                      - kind: sum
                                                                        children:
                                                                          - kind: sum
                                                                            children:
                                                                              - kind: sum
                                                                                children:
                                                                                  - kind: sum
                                                                                    children:
                                                                                      - kind: sum
                                                                                        children:
                                                                                          - kind: sum
                                                                                            children:
                                                                                              - kind: sum
                                                                                                children:
                                                                                                  - kind: sum
                                                                                                    children:
                                                                                                      - kind: sum
                                                                                                        children:
                                                                                                          - kind: sum
                                                                                                            children:
                                                                                                              - kind: sum
                                                                                                                children:
                                                                                                                  - kind: sum
                                                                                                                    children:
                                                                                                                      - kind: sum
                                                                                                                        children:
                                                                                                                          - kind: sum
                                                                                                                            children:
                                                                                                                              - kind: sum
                                                                                                                                children:
                                                                                                                                  - kind: sum
                                                                                                                                    children:
                                                                                                                                      - kind: sum
                                                                                                                                        children:
                                                                                                                                          - kind: sum
                                                                                                                                            children:
                                                                                                                                              - kind: sum
                                                                                                                                                children:
                                                                                                                                                  - kind: sum
                                                                                                                                                    children:
                                                                                                                                                      - kind: sum
                                                                                                                                                        children:
                                                                                                                                                          - kind: sum
                                                                                                                                                            children:
                                                                                                                                                              - kind: sum
                                                                                                                                                                children:
                                                                                                                                                                  - kind: point
                                                                                                                                                                    radius: 1
