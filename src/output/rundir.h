/* The output directory of one run: which files in it are the run's own.
 *
 * Why an object: two runs into one directory used to leave their files mixed
 * (a static run beside the 7 MB history.csv of an earlier transient), and
 * every study joined paths, created folders and checked the MPI rank itself.
 * A run now writes only through its hfdea_rundir, which
 *   - joins paths (hfdea_rundir_path(rd, "plots/strain_voltage.png", ...)) and
 *     creates the folders a file needs;
 *   - keeps a manifest, DIR/.hfdea-manifest (output/schema.h): the hfdea
 *     version, the scenario and study, the start time and every file, folder
 *     and sub-run the run wrote, by path relative to DIR.  An entry is added
 *     (and the manifest rewritten by rename) BEFORE its file is created, so a
 *     run killed at any moment leaves a manifest listing every file it wrote;
 *     a folder is listed after mkdir created it, so a folder that was there
 *     before is never the run's;
 *   - cleans up before a new run: the files the previous hfdea run's manifest
 *     lists are deleted (with their NAME.tmp and NAME.tmp.tmp temporaries),
 *     then its folders if they are empty, then its sub-runs the same way.
 *     Nothing the manifest does not list is deleted: a user's notes.txt
 *     survives.  A non-empty directory without a manifest was not written by
 *     hfdea and is refused (HFDEA_ERR_INPUT, naming what is there), unless
 *     the mode is FORCE: then the run writes over files of the same names and
 *     deletes nothing;
 *   - writes whole files atomically (NAME.tmp, then rename): summary.json,
 *     plots, a static run's steady.csv; streamed tables (history.csv) are
 *     claimed and written row by row by their own writer (output.h);
 *   - gates by rank: only a directory opened as the writer (MPI rank 0; the
 *     caller decides, hfdea_study_run from study/distribute.h) touches the
 *     disk.  A sweep point's folder is a sub-run with its own manifest,
 *     written by the process that runs the point and listed in the sweep's;
 *   - owns the run's tables (output/out_table.h): each is streamed to its
 *     CSV file and/or kept in memory, and read back from either;
 *   - keeps the run's results in memory when asked (hfdea_rundir_keep; the
 *     library's hfdea_run, include/hfdea/run.h): every table, every whole
 *     document (summary.json: its text) and the results of sub-runs.  A run
 *     opened without a directory (hfdea_rundir_open_memory) writes no file
 *     at all: it has tables and documents only, and claiming a file there
 *     (a VTK snapshot, a plot, a checkpoint) is an internal error, so the
 *     studies ask hfdea_rundir_has_files first.
 *
 * Manifest format: text, one item per line, '#' lines are comments:
 *   hfdea-manifest 1        first item: the format and its version
 *   version 0.1.0           hfdea that wrote it
 *   scenario NAME           scenario name
 *   study NAME              static, transient, sweep, frequency-response
 *   started 2025-01-01T12:00:00Z   (UTC)
 *   resumed TIME            the last --resume, if any
 *   finished TIME exit N    written when the run ends (absent: killed)
 *   file PATH | folder PATH | run PATH    in the order they were made
 * A PATH is relative, '/'-separated, without '.', '..' or empty parts.  A
 * manifest that breaks these rules is refused as not hfdea's.
 *
 * Not thread-safe (one run, one thread).  Errors: HFDEA_ERR_INPUT (a
 * directory the run may not use), HFDEA_ERR_IO, HFDEA_ERR_MEMORY,
 * HFDEA_ERR_INTERNAL (a bad relative path, a write on a non-writer), each
 * with a message (HFDEA_ERROR). */
#ifndef HFDEA_OUTPUT_RUNDIR_H
#define HFDEA_OUTPUT_RUNDIR_H

#include <stddef.h>
#include <stdio.h>

#include "output/output.h"

typedef struct hfdea_rundir hfdea_rundir;

typedef enum hfdea_rundir_mode {
  HFDEA_RUNDIR_NEW = 0, /* clean the previous hfdea run; refuse a foreign directory */
  HFDEA_RUNDIR_FORCE,   /* the same, but write into a foreign non-empty directory   */
  HFDEA_RUNDIR_RESUME   /* continue the run there: keep its manifest, delete nothing */
} hfdea_rundir_mode;

/* What the manifest says about the run (strings copied). */
typedef struct hfdea_rundir_info {
  const char *version;  /* hfdea version                         */
  const char *scenario; /* scenario name                         */
  const char *study;    /* study name                            */
} hfdea_rundir_info;

/* Open the output directory of a run.
 *   path    in   the directory (created with its parents if missing; not for
 *                RESUME, which leaves the disk alone until the first write)
 *   mode    in   NEW, FORCE or RESUME
 *   info    in   the manifest's header
 *   writer  in   1: this process writes (MPI rank 0); 0: it only computes, and
 *                every call below leaves the disk alone
 *   out     out  the run directory (hfdea_rundir_free)
 * NEW and FORCE clean the previous run and write a fresh manifest before
 * returning.  HFDEA_ERR_INPUT for a non-empty directory without a manifest
 * (NEW), or whose manifest is not hfdea's (NEW; FORCE ignores it); the
 * directory is then left as it was. */
int hfdea_rundir_open(const char *path, hfdea_rundir_mode mode, const hfdea_rundir_info *info,
                      int writer, hfdea_rundir **out);

/* A run without a directory: it writes no file, and keeps every table and
 * document in memory (hfdea_rundir_take_store).  It is the writer (the
 * process that produces the run's results).
 *   info  in   the run's header (as for a manifest)
 *   out   out  the run directory (hfdea_rundir_free) */
int hfdea_rundir_open_memory(const hfdea_rundir_info *info, hfdea_rundir **out);

/* Also keep the results of this run (and of its sub-runs) in memory, besides
 * its files.  HFDEA_ERR_MEMORY. */
int hfdea_rundir_keep(hfdea_rundir *rd);

/* 1 if the run writes files (the writer of a run with a directory). */
int hfdea_rundir_has_files(const hfdea_rundir *rd);

/* The results kept so far (owned by rd), or NULL when it does not keep. */
struct hfdea_out_store *hfdea_rundir_store(const hfdea_rundir *rd);

/* Take the kept results (ownership to the caller: hfdea_out_store_free);
 * rd keeps nothing more.  NULL when it does not keep. */
struct hfdea_out_store *hfdea_rundir_take_store(hfdea_rundir *rd);

/* Open `rel` (one folder name, e.g. "sweep-001") inside `parent` as a run
 * directory of its own, listed in the parent's manifest as a sub-run when
 * the parent is the writer.  The sub-run is always a writer: the process
 * that runs a sweep point writes its folder.  Mode as the parent's (RESUME
 * is NEW).  A parent without files has sub-runs without files; a parent that
 * keeps its results gets the sub-run's when the sub-run is freed (its
 * store's child `rel`).
 *   parent  in   the enclosing run directory
 *   rel     in   folder name
 *   info    in   the sub-run's manifest header
 *   out     out  the sub-run (hfdea_rundir_free) */
int hfdea_rundir_open_run(hfdea_rundir *parent, const char *rel, const hfdea_rundir_info *info,
                          hfdea_rundir **out);

/* List `rel` as a sub-run another process wrote (a sweep point of another
 * MPI rank).  A no-op unless rd is the writer. */
int hfdea_rundir_add_run(hfdea_rundir *rd, const char *rel);

/* List n sub-runs at once (one manifest rewrite), before any of them is
 * created: a sweep lists all its point folders first, whoever then writes
 * them (a worker process, another MPI rank).  Names already listed are kept
 * once.  A no-op unless rd is the writer. */
int hfdea_rundir_add_runs(hfdea_rundir *rd, const char *const *rel, int n);

/* 1 if DIR/rel is a sub-run whose own manifest says it finished (a
 * `finished` line), else 0 (no folder, no manifest, not hfdea's, killed
 * before its end); *exit_status gets the exit code it finished with. */
int hfdea_rundir_run_finished(const hfdea_rundir *rd, const char *rel, int *exit_status);

/* 1 if this process writes the directory. */
int hfdea_rundir_writes(const hfdea_rundir *rd);

/* The directory's path as opened (owned by rd). */
const char *hfdea_rundir_dir(const hfdea_rundir *rd);

/* Join: out = DIR/rel (size n).  HFDEA_ERR_IO if it does not fit. */
int hfdea_rundir_path(const hfdea_rundir *rd, const char *rel, char *out, size_t n);

/* Claim `rel` for a writer that creates it in place (a streamed table, or a
 * writer that is atomic itself: VTK files, the checkpoint): list it, create
 * its folders, and give its path in out (size n).  HFDEA_ERR_INTERNAL on a
 * non-writer. */
int hfdea_rundir_claim(hfdea_rundir *rd, const char *rel, char *out, size_t n);

/* Begin writing `rel` whole: list it, create its folders, and give the path
 * of its temporary (DIR/rel.tmp) in tmp (size n), to be written and then
 * passed to hfdea_rundir_commit.  HFDEA_ERR_INTERNAL on a non-writer. */
int hfdea_rundir_begin(hfdea_rundir *rd, const char *rel, char *tmp, size_t n);

/* End hfdea_rundir_begin: rc == HFDEA_OK renames DIR/rel.tmp onto DIR/rel;
 * otherwise the temporary is removed.  Returns rc, or HFDEA_ERR_IO if the
 * rename failed. */
int hfdea_rundir_commit(hfdea_rundir *rd, const char *rel, int rc);

/* Write `rel` whole: write(f, ctx) fills the temporary, which is renamed into
 * place on success.  A no-op returning HFDEA_OK on a non-writer. */
int hfdea_rundir_write(hfdea_rundir *rd, const char *rel, int (*write)(FILE *f, void *ctx),
                       void *ctx);

/* Record the end of the run (its exit status) in the manifest.  A no-op on a
 * non-writer or a RESUME directory that was never written to. */
int hfdea_rundir_finish(hfdea_rundir *rd, int exit_status);

/* ---- tables (rundir_table.c) ---------------------------------------------- */

struct hfdea_out_table;
struct hfdea_table_spec;

/* The tables this run wrote to its files and closed, with their rows kept
 * so that the summary and the plots read them back without parsing the
 * files (rundir_table.c); NULL when there are none.  Owned by rd. */
struct hfdea_out_store *hfdea_rundir_closed(const hfdea_rundir *rd);
/* Keep the closed table t (ownership passes to rd, which frees it on
 * failure; one of the same name kept before is replaced).  HFDEA_ERR_MEMORY. */
int hfdea_rundir_keep_closed(hfdea_rundir *rd, struct hfdea_out_table *t);
/* Drop the closed table `rel` (NULL-safe, a no-op when there is none): the
 * run writes that file again. */
void hfdea_rundir_forget_closed(hfdea_rundir *rd, const char *rel);

/* How a table's file is written. */
typedef enum hfdea_table_mode {
  HFDEA_TABLE_STREAM = 0, /* the file itself, row by row (history.csv: a killed run
                             leaves every row so far)                             */
  HFDEA_TABLE_WHOLE       /* a temporary renamed into place when the table is closed
                             (a static run's steady.csv, sweep.csv)              */
} hfdea_table_mode;

/* Open the table `rel` (a file name such as "history.csv") with the columns
 * of spec: its CSV file is created (listed, header written) when the run has
 * files, and its rows are kept when the run keeps its results.
 *   out  out  the table, to be passed to hfdea_rundir_table_close */
int hfdea_rundir_table_open(hfdea_rundir *rd, const char *rel,
                            const struct hfdea_table_spec *spec, hfdea_table_mode mode,
                            struct hfdea_out_table **out);

/* Continue the table an interrupted run wrote (--resume): its file keeps its
 * first keep_rows rows (hfdea_csv_resume) and grows from there.  Needs files;
 * the rows kept in memory are only the new ones. */
int hfdea_rundir_table_resume(hfdea_rundir *rd, const char *rel,
                              const struct hfdea_table_spec *spec, long keep_rows,
                              struct hfdea_out_table **out);

/* Close table *t (NULL-safe; *t = NULL): its file closed (a WHOLE table's
 * temporary renamed into place when rc is HFDEA_OK, removed otherwise), its
 * rows handed to the run's store when it keeps them.
 *   rc  in  the status of what wrote the rows
 * Returns rc, or the close's error when rc is HFDEA_OK. */
int hfdea_rundir_table_close(hfdea_rundir *rd, struct hfdea_out_table **t, int rc);

/* 1 if the run has the table `rel`: kept in memory, or its file written
 * (a run that stopped at once may have none). */
int hfdea_rundir_has_table(const hfdea_rundir *rd, const char *rel);

/* The table `rel` as its CSV file would read (hfdea_table_read): from the
 * rows kept in memory if the run keeps them or opened the table itself and
 * closed it (not a resumed one: rundir_table.c), else from the file.  A table
 * still open reads back with the rows so far only from a file.
 *   out  out  the table (hfdea_table_free) */
int hfdea_rundir_read_table(const hfdea_rundir *rd, const char *rel, hfdea_table *out);

/* Free the object (not the files); *rd = NULL.  NULL-safe. */
void hfdea_rundir_free(hfdea_rundir **rd);

#endif /* HFDEA_OUTPUT_RUNDIR_H */
