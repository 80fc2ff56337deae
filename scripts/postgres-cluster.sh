#!/usr/bin/env bash
# A throwaway PostgreSQL cluster for the tests and the benchmark (Debian's postgresql package,
# installed by install-deps.sh): initdb into a temporary folder, a server on a loopback port
# with trust authentication for its one user, a database "werkbank".
#
#   scripts/postgres-cluster.sh start DIR [PORT]   prints the URI, e.g.
#                                                  postgresql://werkbank@127.0.0.1:54329/werkbank?…
#   scripts/postgres-cluster.sh restart DIR        restarts the server (the tests' "server
#                                                  restarted under load")
#   scripts/postgres-cluster.sh stop DIR           stops the server, removes DIR
#
# initdb refuses to run as root: as root the cluster belongs to the `postgres` user (the
# package creates it). Nothing outside DIR is touched; no system cluster is started.
set -euo pipefail

command=${1:-}
dir=${2:-}
port=${3:-54329}
if [ -z "$command" ] || [ -z "$dir" ]; then
  echo "usage: scripts/postgres-cluster.sh start|stop DIR [PORT]" >&2
  exit 2
fi

bin=$(ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -n 1)
if [ -z "$bin" ] || [ ! -x "$bin/initdb" ]; then
  echo "postgres-cluster: no PostgreSQL server installed (apt-get install postgresql)" >&2
  exit 1
fi

as_owner=()
if [ "$(id -u)" -eq 0 ]; then as_owner=(runuser -u postgres --); fi

case "$command" in
  start)
    mkdir -p "$dir"
    if [ "$(id -u)" -eq 0 ]; then chown postgres "$dir"; fi
    "${as_owner[@]}" "$bin/initdb" -D "$dir/data" -A trust -U werkbank -E UTF8 --locale=C.UTF-8 \
      >"$dir/initdb.log" 2>&1 || { cat "$dir/initdb.log" >&2; exit 1; }
    # Loopback only; the socket in DIR, not /var/run/postgresql.
    "${as_owner[@]}" "$bin/pg_ctl" -D "$dir/data" -l "$dir/server.log" -w -t 30 \
      -o "-c listen_addresses=127.0.0.1 -p $port -k $dir -c max_connections=100" start \
      >/dev/null || { cat "$dir/server.log" >&2; exit 1; }
    "${as_owner[@]}" "$bin/createdb" -h 127.0.0.1 -p "$port" -U werkbank werkbank
    # No TLS and no GSSAPI on loopback (nor their libraries' start-up in every test).
    echo "postgresql://werkbank@127.0.0.1:$port/werkbank?sslmode=disable&gssencmode=disable"
    ;;
  restart)
    "${as_owner[@]}" "$bin/pg_ctl" -D "$dir/data" -l "$dir/server.log" -m fast -w -t 30 restart \
      >/dev/null
    ;;
  stop)
    if [ -d "$dir/data" ]; then
      "${as_owner[@]}" "$bin/pg_ctl" -D "$dir/data" -m fast -w stop >/dev/null 2>&1 || true
    fi
    rm -rf "$dir"
    ;;
  *)
    echo "postgres-cluster: unknown command '$command' (start or stop)" >&2
    exit 2
    ;;
esac
