# Recording and alerting rules for the planning service (compose and cluster alike).
groups:
  - name: gitstar
    rules:
      - record: gitstar:plan_requests:rate1m
        expr: sum by (planner, code) (rate(gitstar_plan_requests_total[1m]))
      - record: gitstar:plan_duration_seconds:p95
        expr: histogram_quantile(0.95, sum by (le) (rate(gitstar_plan_duration_seconds_bucket[5m])))
      - record: gitstar:time_to_first_solution_seconds:p50
        expr: histogram_quantile(0.5, sum by (le) (rate(gitstar_time_to_first_solution_seconds_bucket[5m])))
      - record: gitstar:worker_utilisation:ratio
        expr: sum(gitstar_inflight_plans) / sum(gitstar_workers)
      - alert: GitstarServerDown
        expr: up{job=~"gitstar.*"} == 0
        for: 1m
        labels:
          severity: critical
        annotations:
          summary: "gitstar-server {{ $labels.instance }} does not answer /metrics"
      - alert: GitstarQueueBacklog
        expr: sum(gitstar_queue_depth) > 2 * count(gitstar_workers)
        for: 5m
        labels:
          severity: warning
        annotations:
          summary: "Plans wait for workers for 5 minutes: add pods or workers"
      - alert: GitstarRequestsRejected
        expr: sum(rate(gitstar_plan_requests_total{code="RESOURCE_EXHAUSTED"}[5m])) > 0
        for: 5m
        labels:
          severity: warning
        annotations:
          summary: "The admission queue is full and plans are refused"
