/* A robot's control loop asking fcgd for a grasp over LCM: the small C client
 * of the README. It needs only LCM and the fcgmsg types generated from
 * lcmtypes/ (not libfcg itself).
 *
 *   grasp_client [--lcm-url URL] [--channel-suffix S] [--cycles N] [MESH_PATH]
 *
 * Each cycle sends one request (for MESH_PATH, a file fcgd reads, or an inline
 * unit cube) and keeps running its loop at 10 Hz while it waits; an
 * unanswered request is sent again with the same id, which fcgd answers once.
 * Exit 0 when every cycle got grasps, 1 otherwise.
 *
 * It decodes answers with lcm-gen's typed subscription, to stay short. That
 * decoder (lcm-gen 1.3.1) trusts the lengths in a message: a malformed or
 * hostile message on the reply channel can crash this program or pass for an
 * answer. It is fine where you trust every publisher on the LCM network. A
 * client that must survive anything subscribes raw (lcm_subscribe) and checks
 * the bytes before trusting them: fingerprint, every length and count against
 * the bytes left, string terminators, nothing left over (daemon/README.md,
 * "Decoding answers"; fcg-tool request does so). */
#include <lcm/lcm.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/time.h>
#include <unistd.h>

#include "fcgmsg_grasp_request_t.h"
#include "fcgmsg_grasp_response_t.h"

static int64_t now_us(void) {
    struct timeval tv;
    gettimeofday(&tv, NULL);
    return (int64_t)tv.tv_sec * 1000000 + tv.tv_usec;
}

typedef struct {
    int64_t waiting_for; /* request id of the open request, or -1 */
    int status;          /* its answer's status, once answered */
    int num_grasps;
    fcgmsg_grasp_t best; /* the best grasp, when there is one */
} loop_state;

static void on_response(const lcm_recv_buf_t *rbuf, const char *channel, const fcgmsg_grasp_response_t *msg,
                        void *user) {
    loop_state *s = (loop_state *)user;
    (void)rbuf;
    (void)channel;
    if (msg->request_id != s->waiting_for) return; /* an old answer, or another client's */
    if (msg->status == FCGMSG_GRASP_RESPONSE_T_BUSY) return; /* not an answer: the retry asks again */
    s->status = msg->status;
    s->num_grasps = msg->num_grasps;
    if (msg->num_grasps > 0) s->best = msg->grasps[0];
    else fprintf(stderr, "request %lld: status %d: %s\n", (long long)msg->request_id, msg->status,
                 msg->status_message);
    s->waiting_for = -1;
}

int main(int argc, char **argv) {
    const char *url = NULL, *suffix = "", *mesh_path = "";
    int cycles = 3, i, cycle, failures = 0;
    char request_channel[64], reply_channel[64], client_id[64];
    for (i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--lcm-url") && i + 1 < argc) url = argv[++i];
        else if (!strcmp(argv[i], "--channel-suffix") && i + 1 < argc) suffix = argv[++i];
        else if (!strcmp(argv[i], "--cycles") && i + 1 < argc) cycles = atoi(argv[++i]);
        else if (argv[i][0] != '-') mesh_path = argv[i];
        else {
            fprintf(stderr, "usage: grasp_client [--lcm-url URL] [--channel-suffix S] [--cycles N] [MESH_PATH]\n");
            return 2;
        }
    }
    lcm_t *lcm = lcm_create(url);
    if (!lcm) {
        fprintf(stderr, "grasp_client: lcm_create failed\n");
        return 2;
    }
    snprintf(request_channel, sizeof request_channel, "FCG_GRASP_REQUEST%s", suffix);
    snprintf(reply_channel, sizeof reply_channel, "GRASP_CLIENT_%d%s", (int)getpid(), suffix);
    snprintf(client_id, sizeof client_id, "grasp_client:%d", (int)getpid());
    loop_state state;
    memset(&state, 0, sizeof state);
    state.waiting_for = -1;
    fcgmsg_grasp_response_t_subscription_t *sub =
        fcgmsg_grasp_response_t_subscribe(lcm, reply_channel, on_response, &state);

    /* An inline unit cube, in case no mesh path is given. */
    double cube_v[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    int32_t cube_t[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                             {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
    double *rows_v[8];
    int32_t *rows_t[12];
    for (i = 0; i < 8; ++i) rows_v[i] = cube_v[i];
    for (i = 0; i < 12; ++i) rows_t[i] = cube_t[i];

    fcgmsg_grasp_request_t req;
    memset(&req, 0, sizeof req);
    req.client_id = client_id;
    req.reply_channel = reply_channel;
    req.mesh_path = (char *)mesh_path;
    if (!mesh_path[0]) {
        req.num_vertices = 8;
        req.vertices = rows_v;
        req.num_triangles = 12;
        req.triangles = rows_t;
    }
    req.mu = 0.5;
    req.edge_margin = -1; /* the default margin */

    for (cycle = 0; cycle < cycles; ++cycle) {
        req.request_id = now_us(); /* unique per request; a retry reuses it */
        state.waiting_for = req.request_id;
        state.num_grasps = 0;
        int64_t sent_at = 0, deadline = now_us() + 30 * 1000000LL;
        while (state.waiting_for >= 0 && now_us() < deadline) {
            if (now_us() - sent_at > 1000000) { /* first send, or a retry after 1 s */
                req.utime = sent_at = now_us();
                fcgmsg_grasp_request_t_publish(lcm, request_channel, &req);
            }
            /* ... the robot's 10 Hz control work would run here ... */
            lcm_handle_timeout(lcm, 100);
        }
        if (state.waiting_for >= 0 || state.num_grasps == 0) {
            printf("cycle %d: no grasp\n", cycle);
            ++failures;
            continue;
        }
        printf("cycle %d: %d grasps; best: type %d, faces %d %d %d %d, Q %.4f, epsilon %.5f\n", cycle,
               state.num_grasps, state.best.type, state.best.faces[0], state.best.faces[1], state.best.faces[2],
               state.best.faces[3], state.best.quality, state.best.epsilon);
        for (i = 0; i < 4; ++i)
            printf("  finger %d at (%.4f, %.4f, %.4f) pushing along (%.4f, %.4f, %.4f)\n", i,
                   state.best.contacts[i].point[0], state.best.contacts[i].point[1], state.best.contacts[i].point[2],
                   state.best.contacts[i].force_direction[0], state.best.contacts[i].force_direction[1],
                   state.best.contacts[i].force_direction[2]);
    }
    fcgmsg_grasp_response_t_unsubscribe(lcm, sub);
    lcm_destroy(lcm);
    return failures ? 1 : 0;
}
